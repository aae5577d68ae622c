#pragma once

// Private to gazed_render.

#include <opencv2/core/mat.hpp>

#include "robot_sim/render/internal/gl.h"

namespace gazed::render::internal {

/// The off-screen render target: a framebuffer object with an RGBA8 colour attachment
/// (draw buffer 0), an R16UI object-id attachment (draw buffer 1) and a 24-bit depth
/// attachment, all renderbuffers. Needs the owning context current in every call.
///
/// Rows: the renderer's projection puts image row 0 (the top) at window y = 0, which is
/// also the first row glReadPixels returns, so reads need no flip.
class FrameBuffer {
 public:
  /// Creates the framebuffer with no storage; call Resize() before drawing.
  FrameBuffer();
  ~FrameBuffer();
  FrameBuffer(const FrameBuffer&) = delete;
  FrameBuffer& operator=(const FrameBuffer&) = delete;

  /// (Re)allocates the attachments for `width` x `height` pixels if the size changed.
  /// @throws std::runtime_error if the driver rejects the size or the framebuffer.
  void Resize(int width, int height);

  /// Binds it for drawing, sets the viewport, and clears colour to `background_rgb`, ids
  /// to 0 and depth to the far plane.
  void BindAndClear(const cv::Vec3b& background_rgb);

  /// Reads the colour attachment into `rgb` as CV_8UC3 RGB (reallocated unless it already
  /// has this size and type; a region of interest of a larger image is filled in place).
  void ReadColour(cv::Mat* rgb);

  /// Reads the id attachment into `ids` as CV_16UC1, as ReadColour.
  void ReadIds(cv::Mat* ids);

 private:
  // glReadPixels of `attachment` into `image`, which has the right size and type.
  void Read(GLenum attachment, GLenum format, GLenum type, cv::Mat* image);

  GLuint framebuffer_ = 0;
  GLuint colour_ = 0, ids_ = 0, depth_ = 0;  // renderbuffers
  int width_ = 0, height_ = 0;
};

}  // namespace gazed::render::internal

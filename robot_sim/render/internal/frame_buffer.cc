#include "robot_sim/render/internal/frame_buffer.h"

#include <stdexcept>
#include <string>

namespace gazed::render::internal {

FrameBuffer::FrameBuffer() {
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &colour_);
  glGenRenderbuffers(1, &ids_);
  glGenRenderbuffers(1, &depth_);
}

FrameBuffer::~FrameBuffer() {
  glDeleteRenderbuffers(1, &depth_);
  glDeleteRenderbuffers(1, &ids_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteFramebuffers(1, &framebuffer_);
}

void FrameBuffer::Resize(int width, int height) {
  if (width == width_ && height == height_) return;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const std::pair<GLuint, GLenum> storage[] = {
      {colour_, GL_RGBA8}, {ids_, GL_R16UI}, {depth_, GL_DEPTH_COMPONENT24}};
  const GLenum attachments[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                GL_DEPTH_ATTACHMENT};
  for (int k = 0; k < 3; ++k) {
    glBindRenderbuffer(GL_RENDERBUFFER, storage[k].first);
    glRenderbufferStorage(GL_RENDERBUFFER, storage[k].second, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[k], GL_RENDERBUFFER,
                              storage[k].first);
  }
  const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, draw_buffers);
  width_ = width;
  height_ = height;
  ThrowIfGlError("allocating a " + std::to_string(width) + " x " + std::to_string(height) +
                 " framebuffer");
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    width_ = height_ = 0;
    throw std::runtime_error("gazed_render: the " + std::to_string(width) + " x " +
                             std::to_string(height) +
                             " framebuffer is incomplete (status 0x" +
                             std::to_string(status) + ")");
  }
}

void FrameBuffer::BindAndClear(const cv::Vec3b& background_rgb) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
  const GLfloat colour[] = {background_rgb[0] / 255.0f, background_rgb[1] / 255.0f,
                            background_rgb[2] / 255.0f, 1.0f};
  const GLuint no_object[] = {0, 0, 0, 0};
  const GLfloat far_plane = 1.0f;
  glClearBufferfv(GL_COLOR, 0, colour);
  glClearBufferuiv(GL_COLOR, 1, no_object);
  glClearBufferfv(GL_DEPTH, 0, &far_plane);
}

void FrameBuffer::ReadColour(cv::Mat* rgb) {
  rgb->create(height_, width_, CV_8UC3);
  Read(GL_COLOR_ATTACHMENT0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
}

void FrameBuffer::ReadIds(cv::Mat* ids) {
  ids->create(height_, width_, CV_16UC1);
  Read(GL_COLOR_ATTACHMENT1, GL_RED_INTEGER, GL_UNSIGNED_SHORT, ids);
}

void FrameBuffer::Read(GLenum attachment, GLenum format, GLenum type, cv::Mat* image) {
  if (image->step[0] % image->elemSize() != 0) {  // rows not a whole number of pixels
    image->release();
    image->create(height_, width_, format == GL_RGB ? CV_8UC3 : CV_16UC1);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glReadBuffer(attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, static_cast<GLint>(image->step[0] / image->elemSize()));
  glReadPixels(0, 0, width_, height_, format, type, image->data);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

}  // namespace gazed::render::internal

#pragma once

#include <cstddef>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazed {

/// `image` (CV_8UC3 RGB, or CV_8UC1) as the bytes of a PNG file; "" for an empty image.
/// @throws std::runtime_error if OpenCV cannot encode it.
std::string EncodePng(const cv::Mat& image);

/// A PNG file's bytes as an image: CV_8UC3 RGB or CV_8UC1, as it was encoded; empty for
/// no bytes or bytes that are not a PNG.
cv::Mat DecodePng(const void* data, size_t bytes);

}  // namespace gazed

#include "service/base/png.h"

#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed {

std::string EncodePng(const cv::Mat& image) {
  if (image.empty()) return "";
  cv::Mat bgr;  // imencode takes OpenCV's own order; a new image, so the caller's is left as it is
  if (image.channels() == 3) {
    cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  } else {
    bgr = image;
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", bgr, png)) throw std::runtime_error("OpenCV could not encode a PNG");
  return std::string(png.begin(), png.end());
}

cv::Mat DecodePng(const void* data, size_t bytes) {
  if (data == nullptr || bytes == 0) return {};
  const cv::Mat encoded(1, static_cast<int>(bytes), CV_8UC1, const_cast<void*>(data));
  cv::Mat image = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  return image;
}

}  // namespace gazed

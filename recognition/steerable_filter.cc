#include "recognition/steerable_filter.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::recognition {
namespace {

// E(t) holds harmonics of 2t up to the third (H2 is cubic in cos t, sin t), so eight
// steering angles over [0, pi) give its second harmonic exactly.
constexpr int kAngles = 8;

// The steering weights at angle t (u = x cos t + y sin t, image axes):
// G2(t) = c^2 G2a + 2cs G2b + s^2 G2c and H2(t) = c^3 H2a + 3c^2 s H2b + 3cs^2 H2c + s^3 H2d.
template <size_t N>
std::array<double, N> Steering(double t) {
  const double c = std::cos(t), s = std::sin(t);
  if constexpr (N == 3) return {c * c, 2 * c * s, s * s};
  else return {c * c * c, 3 * c * c * s, 3 * c * s * s, s * s * s};
}

// The second harmonic's cosine (`sine` false) or sine part of (w(t) . b)^2 over t, as the
// upper triangle of a quadratic form in b: (2 / K) sum_k cos 2t_k w_k w_k', off-diagonal
// terms doubled.
template <size_t N>
std::array<float, N*(N + 1) / 2> Harmonic(bool sine) {
  std::array<float, N*(N + 1) / 2> form{};
  for (int k = 0; k < kAngles; ++k) {
    const double t = k * std::numbers::pi / kAngles, weight = 2.0 / kAngles * (sine ? std::sin(2 * t) : std::cos(2 * t));
    const std::array<double, N> w = Steering<N>(t);
    size_t at = 0;
    for (size_t i = 0; i < N; ++i) {
      for (size_t j = i; j < N; ++j) form[at++] += static_cast<float>(weight * w[i] * w[j] * (i == j ? 1 : 2));
    }
  }
  return form;
}

template <size_t N>
float Quadratic(const std::array<float, N*(N + 1) / 2>& form, const std::array<float, N>& b) {
  float sum = 0;
  size_t at = 0;
  for (size_t i = 0; i < N; ++i) {
    for (size_t j = i; j < N; ++j) sum += form[at++] * b[i] * b[j];
  }
  return sum;
}

cv::Mat Taps(const SteerableOptions& options, double (*f)(double)) {
  cv::Mat taps(2 * options.radius_px + 1, 1, CV_32FC1);
  for (int i = -options.radius_px; i <= options.radius_px; ++i) {
    taps.at<float>(i + options.radius_px) = static_cast<float>(f(i * options.spacing));
  }
  return taps;
}

// G2's even factor sums to zero only in the continuum; sampled, it must be made to, or a
// flat region's grey level leaks into the energy.
cv::Mat ZeroSum(cv::Mat taps) {
  taps -= cv::mean(taps)[0];
  return taps;
}

const SteerableOptions& Checked(const SteerableOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("SteerableOptions: " + why);
  return options;
}

}  // namespace

bool SteerableOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("spacing", spacing, 1e-3, 4.0);
  check.InRange("radius_px", radius_px, 1, 16);
  return check.Done(error);
}

SteerableFilter::SteerableFilter(const SteerableOptions& options)
    : g2_(ZeroSum(Taps(Checked(options), [](double x) { return 0.9213 * (2 * x * x - 1) * std::exp(-x * x); }))),
      gauss_(Taps(options, [](double x) { return std::exp(-x * x); })),
      odd_(Taps(options, [](double x) { return x * std::exp(-x * x); })),
      h3_(Taps(options, [](double x) { return 0.9780 * (x * x * x - 2.254 * x) * std::exp(-x * x); })),
      h2_(Taps(options, [](double x) { return 0.9780 * (x * x - 0.7515) * std::exp(-x * x); })),
      g_cos_(Harmonic<3>(false)),
      g_sin_(Harmonic<3>(true)),
      h_cos_(Harmonic<4>(false)),
      h_sin_(Harmonic<4>(true)) {}

OrientationMap SteerableFilter::Apply(const cv::Mat& grey) const {
  if (grey.empty() || grey.type() != CV_8UC1) throw std::invalid_argument("SteerableFilter: the image must be CV_8UC1");
  cv::Mat image;
  grey.convertTo(image, CV_32FC1);
  const auto filter = [&](const cv::Mat& along_x, const cv::Mat& along_y) {
    cv::Mat out;
    cv::sepFilter2D(image, out, CV_32F, along_x, along_y, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    return out;
  };
  const std::array<cv::Mat, 3> g = {filter(g2_, gauss_), filter(odd_, odd_) * 1.843, filter(gauss_, g2_)};
  const std::array<cv::Mat, 4> h = {filter(h3_, gauss_), filter(h2_, odd_), filter(odd_, h2_), filter(gauss_, h3_)};
  OrientationMap map{cv::Mat(grey.size(), CV_32FC1), cv::Mat(grey.size(), CV_32FC1)};
  for (int y = 0; y < grey.rows; ++y) {
    const float *ga = g[0].ptr<float>(y), *gb = g[1].ptr<float>(y), *gc = g[2].ptr<float>(y);
    const float *ha = h[0].ptr<float>(y), *hb = h[1].ptr<float>(y), *hc = h[2].ptr<float>(y), *hd = h[3].ptr<float>(y);
    float* angle = map.angle.ptr<float>(y);
    float* strength = map.strength.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const std::array<float, 3> gx = {ga[x], gb[x], gc[x]};
      const std::array<float, 4> hx = {ha[x], hb[x], hc[x], hd[x]};
      const float c2 = Quadratic<3>(g_cos_, gx) + Quadratic<4>(h_cos_, hx);
      const float s2 = Quadratic<3>(g_sin_, gx) + Quadratic<4>(h_sin_, hx);
      // Maximal energy across the edge: the edge itself runs a quarter turn from there.
      float a = 0.5f * std::atan2(s2, c2) + static_cast<float>(std::numbers::pi / 2);
      if (a >= static_cast<float>(std::numbers::pi)) a -= static_cast<float>(std::numbers::pi);
      angle[x] = a;
      strength[x] = std::hypot(c2, s2);
    }
  }
  return map;
}

}  // namespace gazed::recognition

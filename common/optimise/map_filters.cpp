#include "optimise/map_filters.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace despin::optimise {

namespace {

void check_size(size_t size, int n, const char* what) {
  if (n <= 0 || size != static_cast<size_t>(n) * static_cast<size_t>(n)) {
    throw std::invalid_argument(std::string("map filters: ") + what + " has " +
                                std::to_string(size) + " pixels, expected n² with n = " +
                                std::to_string(n));
  }
}

}  // namespace

int radius_in_pixels(double radius_rad, double pixel_pitch_rad) {
  if (!(pixel_pitch_rad > 0.0) || !(radius_rad >= 0.0) || !std::isfinite(radius_rad)) {
    throw std::invalid_argument("map filters: radius " + std::to_string(radius_rad) +
                                " rad / pitch " + std::to_string(pixel_pitch_rad) +
                                " rad: need radius >= 0 and pitch > 0");
  }
  return static_cast<int>(std::ceil(radius_rad / pixel_pitch_rad - 1e-6));
}

std::vector<uint8_t> erode_mask(const std::vector<uint8_t>& mask, int n, int radius_px) {
  check_size(mask.size(), n, "mask");
  if (radius_px < 0) {
    throw std::invalid_argument("map filters: erosion radius " + std::to_string(radius_px) +
                                " px, need >= 0");
  }
  if (radius_px == 0) return mask;
  cv::Mat src(n, n, CV_8U, const_cast<uint8_t*>(mask.data()));
  std::vector<uint8_t> out(mask.size(), 0);
  cv::Mat dst(n, n, CV_8U, out.data());
  const cv::Mat kernel = cv::getStructuringElement(
      cv::MORPH_ELLIPSE, cv::Size(2 * radius_px + 1, 2 * radius_px + 1));
  cv::erode(src, dst, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

std::vector<float> lowpass_merit(const std::vector<float>& merit,
                                 const std::vector<uint8_t>& valid, int n, double sigma_px) {
  check_size(merit.size(), n, "merit");
  check_size(valid.size(), n, "valid mask");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> out(merit.size(), nan);
  if (!(sigma_px > 0.0)) {
    for (size_t k = 0; k < merit.size(); ++k) {
      if (valid[k]) out[k] = merit[k];
    }
    return out;
  }
  cv::Mat weighted(n, n, CV_64F), weight(n, n, CV_64F);
  for (int v = 0; v < n; ++v) {
    for (int u = 0; u < n; ++u) {
      const size_t k = static_cast<size_t>(v) * n + u;
      const bool ok = valid[k] != 0;
      weight.at<double>(v, u) = ok ? 1.0 : 0.0;
      weighted.at<double>(v, u) = ok ? static_cast<double>(merit[k]) : 0.0;
    }
  }
  const int half = static_cast<int>(std::ceil(4.0 * sigma_px));
  const cv::Size ksize(2 * half + 1, 2 * half + 1);
  cv::Mat num, den;
  cv::GaussianBlur(weighted, num, ksize, sigma_px, sigma_px, cv::BORDER_CONSTANT);
  cv::GaussianBlur(weight, den, ksize, sigma_px, sigma_px, cv::BORDER_CONSTANT);
  for (int v = 0; v < n; ++v) {
    for (int u = 0; u < n; ++u) {
      const size_t k = static_cast<size_t>(v) * n + u;
      if (valid[k]) out[k] = static_cast<float>(num.at<double>(v, u) / den.at<double>(v, u));
    }
  }
  return out;
}

std::vector<int> select_candidates(const std::vector<float>& merit,
                                   const std::vector<uint8_t>& mask, int n, int count,
                                   int min_separation_px) {
  check_size(merit.size(), n, "merit");
  check_size(mask.size(), n, "mask");
  std::vector<int> order;
  for (int k = 0; k < n * n; ++k) {
    if (mask[static_cast<size_t>(k)] && std::isfinite(merit[static_cast<size_t>(k)])) {
      order.push_back(k);
    }
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const float ma = merit[static_cast<size_t>(a)], mb = merit[static_cast<size_t>(b)];
    return ma < mb || (ma == mb && a < b);
  });
  std::vector<int> chosen;
  for (int k : order) {
    if (static_cast<int>(chosen.size()) >= count) break;
    const int u = k % n, v = k / n;
    const bool far = std::all_of(chosen.begin(), chosen.end(), [&](int c) {
      return std::max(std::abs(c % n - u), std::abs(c / n - v)) >= min_separation_px;
    });
    if (far) chosen.push_back(k);
  }
  return chosen;
}

}  // namespace despin::optimise

#include "optimise/map_pictures.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace despin::optimise {

namespace {

const std::vector<float>* float_map(const MeritMaps& m, MapKind kind) {
  switch (kind) {
    case MapKind::kLx: return &m.Lx;
    case MapKind::kLy: return &m.Ly;
    case MapKind::kLz: return &m.Lz;
    case MapKind::kE: return &m.E;
    case MapKind::kCosI: return &m.cos_i;
    case MapKind::kPhi: return &m.phi;
    case MapKind::kMerit: return &m.merit;
    case MapKind::kMeritFiltered: return &m.merit_filtered;
    default: return nullptr;
  }
}

std::string label(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

const char* map_name(MapKind kind) {
  switch (kind) {
    case MapKind::kLx: return "Lx";
    case MapKind::kLy: return "Ly";
    case MapKind::kLz: return "Lz";
    case MapKind::kE: return "E";
    case MapKind::kCosI: return "cos_i";
    case MapKind::kPhi: return "phi";
    case MapKind::kMerit: return "merit";
    case MapKind::kMeritFiltered: return "merit_filtered";
    case MapKind::kValid: return "valid";
    case MapKind::kValidEroded: return "valid_eroded";
  }
  return "?";
}

cv::Mat render_map_image(const MeritMaps& maps, MapKind kind, const MapPictureOptions& opt) {
  const int n = maps.n;
  const size_t count = static_cast<size_t>(n) * static_cast<size_t>(n);
  if (n <= 0 || maps.valid.size() != count) {
    throw std::invalid_argument("map picture: maps are empty (n = " + std::to_string(n) +
                                "); render them with AimOptimiser::step first");
  }
  if (opt.scale < 1 || opt.scale > 64) {
    throw std::invalid_argument("map picture: scale = " + std::to_string(opt.scale) +
                                ", allowed [1, 64]");
  }
  // 1. Map values to 8-bit levels (0..255) and a mask of pixels that carry a value.
  cv::Mat level(n, n, CV_8U, cv::Scalar(0));
  cv::Mat has(n, n, CV_8U, cv::Scalar(0));
  double lo = 0.0, hi = 1.0;
  const std::vector<float>* values = float_map(maps, kind);
  if (values != nullptr) {
    lo = INFINITY;
    hi = -INFINITY;
    for (float x : *values) {
      if (std::isfinite(x)) {
        lo = std::min(lo, static_cast<double>(x));
        hi = std::max(hi, static_cast<double>(x));
      }
    }
    if (!(lo <= hi)) lo = hi = 0.0;
    const double span = hi > lo ? hi - lo : 1.0;
    for (size_t k = 0; k < count; ++k) {
      const float x = (*values)[k];
      if (!std::isfinite(x)) continue;
      has.data[k] = 1;
      level.data[k] = static_cast<uint8_t>(std::lround(255.0 * (x - lo) / span));
    }
  } else {
    const std::vector<uint8_t>& mask = kind == MapKind::kValid ? maps.valid : maps.valid_eroded;
    for (size_t k = 0; k < count; ++k) {
      has.data[k] = mask[k] ? 1 : 0;
      level.data[k] = 255;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(level, colour, cv::COLORMAP_VIRIDIS);
  for (size_t k = 0; k < count; ++k) {
    if (!has.data[k]) colour.at<cv::Vec3b>(static_cast<int>(k) / n, static_cast<int>(k) % n) =
        kInvalidBgr;
  }
  // 2. Scale up, draw overlays.
  const int s = opt.scale, side = n * s;
  cv::Mat big;
  cv::resize(colour, big, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
  auto to_px = [&](const Vec3& r_B, cv::Point& p) {
    double u = 0, v = 0;
    if (!maps.project_B(r_B, u, v)) return false;
    p = cv::Point(static_cast<int>(std::lround((u + 0.5) * s)),
                  static_cast<int>(std::lround((v + 0.5) * s)));
    return true;
  };
  for (const Vec3& r : opt.overlay_points_B_m) {
    cv::Point p;
    if (to_px(r, p)) cv::circle(big, p, std::max(1, s / 2), cv::Scalar(160, 160, 255), cv::FILLED);
  }
  if (opt.aim_point_B_m) {
    cv::Point p;
    if (to_px(*opt.aim_point_B_m, p)) {
      cv::drawMarker(big, p, cv::Scalar(0, 0, 255), cv::MARKER_CROSS, std::max(9, 3 * s),
                     std::max(1, s / 2));
    }
  }
  // 3. Compose with the colour bar (max at the top).
  const int height = std::max(side, 64);
  const int width = side + (opt.colour_bar ? kBarWidth : 0);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  big.copyTo(img(cv::Rect(0, 0, side, side)));
  if (opt.colour_bar) {
    const int top = 10, bottom = height - 10, x0 = side + 8, bar_w = 16;
    cv::Mat ramp(bottom - top, 1, CV_8U);
    for (int i = 0; i < ramp.rows; ++i) {
      ramp.at<uint8_t>(i) = static_cast<uint8_t>(
          std::lround(255.0 * (ramp.rows - 1 - i) / std::max(1, ramp.rows - 1)));
    }
    cv::Mat ramp_c;
    cv::applyColorMap(ramp, ramp_c, cv::COLORMAP_VIRIDIS);
    cv::resize(ramp_c, ramp_c, cv::Size(bar_w, ramp.rows), 0, 0, cv::INTER_NEAREST);
    ramp_c.copyTo(img(cv::Rect(x0, top, bar_w, ramp.rows)));
    const cv::Scalar ink(0, 0, 0);
    cv::putText(img, label(hi), cv::Point(x0 + bar_w + 4, top + 10), cv::FONT_HERSHEY_SIMPLEX,
                0.35, ink, 1, cv::LINE_AA);
    cv::putText(img, label(lo), cv::Point(x0 + bar_w + 4, bottom), cv::FONT_HERSHEY_SIMPLEX,
                0.35, ink, 1, cv::LINE_AA);
    cv::putText(img, map_name(kind), cv::Point(x0 + bar_w + 4, (top + bottom) / 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1, cv::LINE_AA);
  }
  return img;
}

void write_map_png(const MeritMaps& maps, MapKind kind, const std::string& path,
                   const MapPictureOptions& opt) {
  const cv::Mat img = render_map_image(maps, kind, opt);
  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("map picture: cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("map picture: cannot write " + path);
}

}  // namespace despin::optimise

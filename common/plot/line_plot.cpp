#include "plot/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace despin::plot {

namespace {

cv::Scalar bgr(unsigned rgb) { return cv::Scalar(rgb & 0xff, (rgb >> 8) & 0xff, (rgb >> 16) & 0xff); }

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `n` ticks over `span`.
double nice_step(double span, int n) {
  const double raw = span / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

}  // namespace

void write_png(const LinePlot& plot, const std::string& path) {
  const int W = plot.width_px, H = plot.height_px;
  const int left = 110, right = 30, top = 64, bottom = 70;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : plot.series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]); x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]); y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 <= x0) x1 = x0 + 1.0;
  if (y1 <= y0) { const double pad = std::max(std::abs(y0) * 0.1, 1e-12); y0 -= pad; y1 += pad; }
  const double ypad = 0.05 * (y1 - y0);
  y0 -= ypad; y1 += ypad;

  const int pw = W - left - right, ph = H - top - bottom;
  auto px = [&](double x) { return left + static_cast<int>(std::lround((x - x0) / (x1 - x0) * pw)); };
  auto py = [&](double y) { return top + ph - static_cast<int>(std::lround((y - y0) / (y1 - y0) * ph)); };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);

  // Grid and ticks.
  const double xs = nice_step(x1 - x0, 8), ys = nice_step(y1 - y0, 6);
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + 1e-12 * xs; v += xs) {
    cv::line(img, {px(v), top}, {px(v), top + ph}, grid, 1);
    cv::putText(img, tick_label(v), {px(v) - 20, top + ph + 20}, font, 0.45, black, 1, cv::LINE_AA);
  }
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + 1e-12 * ys; v += ys) {
    cv::line(img, {left, py(v)}, {left + pw, py(v)}, grid, 1);
    cv::putText(img, tick_label(std::abs(v) < 1e-12 * ys ? 0.0 : v), {8, py(v) + 5}, font, 0.45,
                black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {left + pw, top + ph}, black, 1);

  // Series.
  for (const auto& s : plot.series) {
    const cv::Scalar c = bgr(s.rgb);
    for (size_t i = 0; i + 1 < s.x.size() && i + 1 < s.y.size(); ++i) {
      cv::line(img, {px(s.x[i]), py(s.y[i])}, {px(s.x[i + 1]), py(s.y[i + 1])}, c, 2, cv::LINE_AA);
    }
    if (s.markers || s.x.size() == 1) {
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        cv::circle(img, {px(s.x[i]), py(s.y[i])}, 4, c, cv::FILLED, cv::LINE_AA);
      }
    }
  }

  // Labels and legend.
  int baseline = 0;
  const cv::Size title_size = cv::getTextSize(plot.title, font, 0.7, 1, &baseline);
  cv::putText(img, plot.title, {(W - title_size.width) / 2, 26}, font, 0.7, black, 1, cv::LINE_AA);
  cv::putText(img, plot.x_label, {left + pw / 2 - 60, H - 20}, font, 0.55, black, 1, cv::LINE_AA);
  cv::putText(img, plot.y_label, {8, top - 12}, font, 0.5, black, 1, cv::LINE_AA);
  // Legend: top right inside the frame, on a white box sized to the longest label.
  int label_w = 0;
  for (const auto& s : plot.series) {
    label_w = std::max(label_w, cv::getTextSize(s.label, font, 0.5, 1, &baseline).width);
  }
  if (!plot.series.empty()) {
    const int box_w = label_w + 56, box_h = 22 * static_cast<int>(plot.series.size()) + 8;
    const int bx = left + pw - box_w - 8, by = top + 8;
    cv::rectangle(img, {bx, by}, {bx + box_w, by + box_h}, cv::Scalar(255, 255, 255), cv::FILLED);
    cv::rectangle(img, {bx, by}, {bx + box_w, by + box_h}, grid, 1);
    int ly = by + 20;
    for (const auto& s : plot.series) {
      cv::line(img, {bx + 8, ly - 5}, {bx + 38, ly - 5}, bgr(s.rgb), 3);
      cv::putText(img, s.label, {bx + 46, ly}, font, 0.5, black, 1, cv::LINE_AA);
      ly += 22;
    }
  }
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write plot " + path);
}

}  // namespace despin::plot

// Minimal line charts written as PNG (OpenCV drawing): enough for the mission plots
// (ω components and ΔL per pulse over time, paper Fig. 5; sweeps, paper Fig. 7).
#pragma once

#include <string>
#include <vector>

namespace despin::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;
  unsigned rgb = 0x1f77b4;  // line colour
  bool markers = false;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width_px = 1000, height_px = 600;
};

// Throws std::runtime_error naming the path when it cannot be written.
void write_png(const LinePlot& plot, const std::string& path);

}  // namespace despin::plot

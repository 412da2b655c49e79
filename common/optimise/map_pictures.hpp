// Pictures of the merit maps, like the paper's Figs. 2, 6 and 8: a colour-mapped view from
// the laser, invalid pixels grey, optional hit points and aim cross, and a colour bar.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "optimise/merit_maps.hpp"

namespace despin::optimise {

enum class MapKind { kLx, kLy, kLz, kE, kCosI, kPhi, kMerit, kMeritFiltered, kValid, kValidEroded };

const char* map_name(MapKind kind);  // "Lx", ..., "merit_filtered", "valid_eroded"

struct MapPictureOptions {
  int scale = 4;                           // each map pixel becomes scale×scale [1, 64]
  bool colour_bar = true;                  // bar of kBarWidth px with min / max labels
  std::vector<Vec3> overlay_points_B_m;    // e.g. previous hit points (drawn light red)
  std::optional<Vec3> aim_point_B_m;       // drawn as a red cross
};

inline constexpr int kBarWidth = 110;                      // px, when colour_bar
inline const cv::Vec3b kInvalidBgr{96, 96, 96};            // grey

// Width = n·scale (+ kBarWidth), height = max(n·scale, 64).
cv::Mat render_map_image(const MeritMaps& maps, MapKind kind, const MapPictureOptions& opt = {});

// Writes render_map_image(...) as PNG; throws std::runtime_error naming the path on failure.
void write_map_png(const MeritMaps& maps, MapKind kind, const std::string& path,
                   const MapPictureOptions& opt = {});

}  // namespace despin::optimise

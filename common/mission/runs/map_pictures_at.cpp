#include "mission/runs/map_pictures_at.hpp"

#include <filesystem>

#include "optimise/map_pictures.hpp"

namespace despin::mission {

void write_map_pictures(const optimise::MeritMaps& maps, bool robust, uint64_t seq,
                        const std::vector<Vec3>& earlier_aims_B_m,
                        const optimise::AimDecision& aim, const std::string& dir) {
  std::filesystem::create_directories(dir);
  optimise::MapPictureOptions opt;
  opt.overlay_points_B_m = earlier_aims_B_m;
  if (!aim.hold_fire) opt.aim_point_B_m = aim.aim_point_B_m;
  std::vector<optimise::MapKind> kinds{optimise::MapKind::kMerit, optimise::MapKind::kLx,
                                       optimise::MapKind::kLy, optimise::MapKind::kLz};
  if (robust) kinds.push_back(optimise::MapKind::kMeritFiltered);
  for (const auto kind : kinds) {
    optimise::write_map_png(maps, kind,
                            dir + "/" + std::to_string(seq) + "_" + optimise::map_name(kind) + ".png", opt);
  }
}

}  // namespace despin::mission

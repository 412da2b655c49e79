#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "optimise/aim_optimiser.hpp"
#include "optimise/map_pictures.hpp"
#include "optimise_rig.hpp"

namespace despin::optimise {
namespace {

TEST(MapPictures, PngRoundTripsWithTheDocumentedSizeAndGreyInvalidPixels) {
  test::Rig rig(test::box(Vec3(0.5, 0.7, 0.4)));
  OptimiserConfig c;
  c.map_resolution = 32;
  AimOptimiser opt(*rig.scene, rig.materials, *rig.tracer, c);
  const Quat q(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  const AimDecision d = opt.step({0, q, Vec3(0, 0, 0.8), Vec3(-80, 0, 0)});
  ASSERT_FALSE(d.hold_fire);

  MapPictureOptions o;
  o.scale = 3;
  o.aim_point_B_m = d.aim_point_B_m;
  // Earlier hits (paper Fig. 8): the full beam's hit points at the chosen aim.
  trace::PulseInput fired{q, Vec3(-80, 0, 0), d.aim_dir_N, {}, true};
  for (const auto& h : rig.tracer->fire(fired).hit_points) o.overlay_points_B_m.push_back(h.r_B_m);
  ASSERT_FALSE(o.overlay_points_B_m.empty());
  const std::string path =
      (std::filesystem::temp_directory_path() / "despin_test_merit_map.png").string();
  for (MapKind kind : {MapKind::kLz, MapKind::kMeritFiltered, MapKind::kValid}) {
    write_map_png(opt.maps(), kind, path, o);
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << map_name(kind);
    EXPECT_EQ(img.cols, 32 * 3 + kBarWidth);
    EXPECT_EQ(img.rows, std::max(32 * 3, 64));
    // The corner pixel looks past the box (the view is 5 % wider than its bounding sphere).
    EXPECT_EQ(img.at<cv::Vec3b>(0, 0), kInvalidBgr) << map_name(kind);
  }
  std::filesystem::remove(path);
  EXPECT_THROW(write_map_png(opt.maps(), MapKind::kLz, "/nonexistent-dir/x.png", o),
               std::runtime_error);
  EXPECT_THROW(render_map_image(MeritMaps{}, MapKind::kLz), std::invalid_argument);
}

}  // namespace
}  // namespace despin::optimise

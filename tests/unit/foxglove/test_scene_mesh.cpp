// The scene of a real scenario's announced text: the mesh the cores load, placed at the
// centre of mass, with the laser where the scenario puts it.
#include <gtest/gtest.h>

#include "foxglove/scene_mesh.hpp"
#include "geometry/mesh_loader.hpp"
#include "mission/cores/target_model.hpp"
#include "scenario/scenario_loader.hpp"

TEST(SceneMesh, FromAnnouncedTextAsTheCoresPlaceIt) {
  const auto scn = despin::scenario::load_scenario(std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt");
  const despin::mission::TargetModel model(scn);
  const auto s = despin::foxglove::scene_mesh_from_scenario_text(despin::scenario::resolved_text(scn));
  ASSERT_EQ(s.triangles.size(), model.mesh().triangles.size());
  ASSERT_EQ(s.vertices_B_m.size(), model.mesh().vertices_m.size());
  EXPECT_DOUBLE_EQ(s.vertices_B_m[3][1], model.mesh().vertices_m[3].y());
  EXPECT_EQ(s.material_names, model.mesh().material_names);
  EXPECT_DOUBLE_EQ(s.laser_position_N_m[0], scn.laser_position_N_m.x());
  EXPECT_GT(s.bounding_radius_m, 0.1);
}

TEST(SceneMesh, BadTextIsRefusedWithTheLoadersMessage) {
  try {
    despin::foxglove::scene_mesh_from_scenario_text("target { mesh_path: ");
    FAIL() << "a broken scenario text was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("announced scenario"), std::string::npos) << e.what();
  }
}

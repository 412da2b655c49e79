// The derived channels from samples serialized by Fast DDS's generated code, with a fixed
// two-material box as the mesh: the FrameTransform means q_BN, the mesh is sent whole once
// per scenario, the pulse marks follow the aims, the events are logged.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "cdr_samples.hpp"
#include "foxglove/derived_channels.hpp"

namespace fx = despin::foxglove;
using nlohmann::json;

namespace {

fx::SceneMesh box_mesh() {  // a unit cube: 12 triangles, faces 0..3 of material 1, the rest 0
  fx::SceneMesh m;
  for (int i = 0; i < 8; ++i) m.vertices_B_m.push_back({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5});
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (int i = 0; i < 12; ++i) {
    m.triangles.push_back({f[i][0], f[i][1], f[i][2]});
    m.face_material.push_back(i < 4 ? 1 : 0);
  }
  m.material_names = {"aluminium", "solar_cell"};
  m.laser_position_N_m = {-80, 0, 0};
  m.bounding_radius_m = std::sqrt(0.75);
  return m;
}

std::vector<std::uint8_t> scenario_sample(std::uint64_t hash) {
  despin::ScenarioAnnouncement a;
  a.seq(1);
  a.target_id("box");
  a.scenario_text("# fixed in this test");
  a.scenario_hash(hash);
  return cdr_of<despin::ScenarioAnnouncement, despin::ScenarioAnnouncementPubSubType>(a);
}

fx::DerivedChannels with_box(int* loads = nullptr) {
  return fx::DerivedChannels([loads](const std::string&) {
    if (loads) ++*loads;
    return box_mesh();
  });
}

std::vector<json> on(fx::DerivedChannels& d, std::string_view topic, const std::vector<std::uint8_t>& b, std::size_t channel) {
  std::vector<json> out;
  for (auto& m : d.on_sample(topic, b, 1'700'000'000'123'456'789ULL))
    if (m.channel == channel) out.push_back(json::parse(m.json));
  return out;
}

}  // namespace

TEST(DerivedChannels, FrameTransformIsQBNAsChildInParent) {
  // q_BN: 90° about z (w, x, y, z) = (cos 45°, 0, 0, sin 45°): B's x axis is N's y axis.
  despin::TwinState s;
  s.seq(7);
  s.t_s(12.25);
  s.target_id("box");
  const double c = std::cos(M_PI / 4), sn = std::sin(M_PI / 4);
  s.q_BN_wxyz({c, 0, 0, sn});
  auto d = with_box();
  const auto tf = on(d, "despin_TwinState", cdr_of<despin::TwinState, despin::TwinStatePubSubType>(s), fx::kFrames);
  ASSERT_EQ(tf.size(), 1u);
  const json& t = tf[0];
  EXPECT_EQ(t["parent_frame_id"], "N");
  EXPECT_EQ(t["child_frame_id"], "B");
  EXPECT_EQ(t["timestamp"]["sec"], 12);
  EXPECT_EQ(t["timestamp"]["nsec"], 250000000);
  EXPECT_DOUBLE_EQ(t["rotation"]["w"].get<double>(), c);
  EXPECT_DOUBLE_EQ(t["rotation"]["x"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t["rotation"]["z"].get<double>(), sn);
  // Foxglove: a point p of the child frame is R p + t in the parent frame. Applied to B's x
  // axis it must give v_N = q_BN * v_B = N's y axis.
  const Eigen::Quaterniond fox(t["rotation"]["w"].get<double>(), t["rotation"]["x"].get<double>(),
                               t["rotation"]["y"].get<double>(), t["rotation"]["z"].get<double>());
  const Eigen::Vector3d p_N = fox * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(p_N.x(), 0.0, 1e-15);
  EXPECT_NEAR(p_N.y(), 1.0, 1e-15);
}

TEST(DerivedChannels, MeshOncePerScenarioColouredByMaterial) {
  int loads = 0;
  auto d = with_box(&loads);
  const auto scene = on(d, "despin_ScenarioAnnouncement", scenario_sample(42), fx::kTargetScene);
  ASSERT_EQ(scene.size(), 1u);
  const json& target = scene[0]["entities"][0];
  EXPECT_EQ(target["id"], "target");
  EXPECT_EQ(target["frame_id"], "B");
  EXPECT_TRUE(target["frame_locked"].get<bool>());
  ASSERT_EQ(target["triangles"].size(), 2u);  // one list per material
  std::size_t triangles = 0;
  for (const auto& list : target["triangles"]) {
    triangles += list["indices"].size() / 3;
    for (const auto& i : list["indices"]) EXPECT_LT(i.get<std::size_t>(), list["points"].size());
  }
  EXPECT_EQ(triangles, 12u);
  EXPECT_EQ(target["triangles"][0]["indices"].size(), 8u * 3);  // material 0: 8 faces
  EXPECT_NE(target["triangles"][0]["color"], target["triangles"][1]["color"]);
  EXPECT_EQ(scene[0]["entities"][1]["spheres"][0]["pose"]["position"]["x"], -80.0);  // the laser
  // The same scenario again: no second mesh, no reload; a new one: a new mesh.
  EXPECT_TRUE(on(d, "despin_ScenarioAnnouncement", scenario_sample(42), fx::kTargetScene).empty());
  EXPECT_EQ(on(d, "despin_ScenarioAnnouncement", scenario_sample(43), fx::kTargetScene).size(), 1u);
  EXPECT_EQ(loads, 2);
}

TEST(DerivedChannels, PulseMarksFollowTheAims) {
  auto d = with_box();
  on(d, "despin_ScenarioAnnouncement", scenario_sample(1), fx::kTargetScene);
  auto aim_and_result = [&](std::uint64_t k, bool hold, int hits) {
    despin::AimCommand a;
    a.seq(k);
    a.t_s(0.05 * k);
    a.hold_fire(hold);
    a.aim_dir_N({1, 0, 0});
    a.aim_point_B_m({-0.5, 0.1 * k, 0.0});
    on(d, "despin_AimCommand", cdr_of<despin::AimCommand, despin::AimCommandPubSubType>(a), fx::kPulseScene);
    despin::PulseResult r;
    r.seq(k);
    r.t_s(0.05 * k);
    r.hits(hits);
    r.held(hold);
    const auto s = on(d, "despin_PulseResult", cdr_of<despin::PulseResult, despin::PulseResultPubSubType>(r), fx::kPulseScene);
    EXPECT_EQ(s.size(), 1u);
    return s.at(0);
  };
  auto hits = [](const json& scene) -> std::optional<std::size_t> {
    for (const auto& e : scene["entities"])
      if (e["id"] == "hits") return e["spheres"].size();
    return std::nullopt;
  };
  const json p1 = aim_and_result(1, false, 1500);  // pulse scene 0: with the hits
  ASSERT_EQ(p1["entities"][0]["id"], "aim");
  EXPECT_DOUBLE_EQ(p1["entities"][0]["spheres"][0]["pose"]["position"]["y"].get<double>(), 0.1);
  const json& beam = p1["entities"][1]["lines"][0]["points"];
  EXPECT_EQ(beam[0]["x"], -80.0);  // from the laser along aim_dir_N past the target
  EXPECT_GT(beam[1]["x"].get<double>(), 0.5);
  EXPECT_EQ(hits(p1), 1u);
  EXPECT_FALSE(hits(aim_and_result(2, false, 0)));  // scene 1: hits left out (the last one stands)
  const json held = aim_and_result(3, true, 0);
  EXPECT_TRUE(held["entities"][0]["spheres"].empty());
  EXPECT_TRUE(held["entities"][1]["lines"].empty());
  for (std::uint64_t k = 4; k <= 8; ++k) aim_and_result(k, false, 10);  // scenes 3..7; 4..8 hit
  EXPECT_EQ(hits(aim_and_result(9, false, 10)), 7u);  // scene 8: 1, 4..9 hit
  for (std::uint64_t k = 10; k < 10 + fx::DerivedChannels::kRecentHits * 2; ++k) aim_and_result(k, false, 10);
  std::optional<std::size_t> last;
  for (std::uint64_t k = 100; k < 100 + fx::DerivedChannels::kHitsEvery && !last; ++k) last = hits(aim_and_result(k, false, 10));
  EXPECT_EQ(last, fx::DerivedChannels::kRecentHits);
}

TEST(DerivedChannels, AResultBeforeItsAimWaitsForItMarksInSeqOrder) {
  auto d = with_box();
  on(d, "despin_ScenarioAnnouncement", scenario_sample(1), fx::kTargetScene);
  auto result = [&](std::uint64_t k) {
    despin::PulseResult r;
    r.seq(k);
    r.hits(5);
    return on(d, "despin_PulseResult", cdr_of<despin::PulseResult, despin::PulseResultPubSubType>(r), fx::kPulseScene);
  };
  auto aim = [&](std::uint64_t k) {
    despin::AimCommand a;
    a.seq(k);
    a.aim_point_B_m({0.5, 0.0, 0.01 * k});
    return on(d, "despin_AimCommand", cdr_of<despin::AimCommand, despin::AimCommandPubSubType>(a), fx::kPulseScene);
  };
  EXPECT_TRUE(result(1).empty());  // its aim not in yet
  EXPECT_TRUE(result(2).empty());
  EXPECT_TRUE(aim(2).empty());     // pulse 1 still first in line
  const auto both = aim(1);
  ASSERT_EQ(both.size(), 2u);      // 1 then 2
  EXPECT_DOUBLE_EQ(both[0]["entities"][0]["spheres"][0]["pose"]["position"]["z"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(both[1]["entities"][0]["spheres"][0]["pose"]["position"]["z"].get<double>(), 0.02);
  // An aim that never comes: its result goes out unaimed once kMaxWaiting later ones wait.
  std::size_t out = result(3).size();
  for (std::uint64_t k = 4; k <= 3 + fx::DerivedChannels::kMaxWaiting; ++k) out += result(k).size();
  ASSERT_EQ(out, 1u);
  const auto rest = aim(4);
  ASSERT_EQ(rest.size(), 1u);  // 4 aimed; 5.. still wait
}

// A lost AimCommand is repaired at its writer's next heartbeat: a result waits up to
// kAimWaitNs of log time for its aim (the later ones behind it), then goes out unaimed.
TEST(DerivedChannels, AResultWaitsForItsAimABoundedTime) {
  auto d = with_box();
  on(d, "despin_ScenarioAnnouncement", scenario_sample(1), fx::kTargetScene);
  const std::uint64_t t0 = 1'700'000'000'000'000'000ULL;
  auto result = [&](std::uint64_t k, std::uint64_t t_ns) {
    despin::PulseResult r;
    r.seq(k);
    r.hits(5);
    std::size_t marks = 0;
    for (auto& m : d.on_sample("despin_PulseResult", cdr_of<despin::PulseResult, despin::PulseResultPubSubType>(r), t_ns))
      marks += m.channel == fx::kPulseScene;
    return marks;
  };
  EXPECT_EQ(result(1, t0), 0u);  // its aim is late
  for (std::uint64_t k = 2; k <= 200; ++k)  // 200 results within 0.2 s: all still wait
    EXPECT_EQ(result(k, t0 + k * 1'000'000), 0u) << k;
  // The next result 1 s after the first: the first goes out unaimed, and with it each one that
  // has waited as long (none else: they came later).
  EXPECT_EQ(result(201, t0 + fx::DerivedChannels::kAimWaitNs), 1u);
  EXPECT_EQ(result(202, t0 + fx::DerivedChannels::kAimWaitNs + 150'000'000), 149u);  // 2..150
}

// A reader may match the scenario's writer after the first pulses' writers (the console under
// load): those pulses wait and are placed, in seq order and aimed, once the scene is there.
TEST(DerivedChannels, PulsesBeforeTheScenarioArePlacedWhenItComes) {
  auto d = with_box();
  const std::uint64_t n = 3 * fx::DerivedChannels::kMaxWaiting;  // more than a result waits for an aim
  for (std::uint64_t k = 1; k <= n; ++k) {
    despin::AimCommand a;
    a.seq(k);
    a.aim_point_B_m({0.5, 0.0, 0.01 * k});
    EXPECT_TRUE(on(d, "despin_AimCommand", cdr_of<despin::AimCommand, despin::AimCommandPubSubType>(a), fx::kPulseScene).empty());
    despin::PulseResult r;
    r.seq(k);
    r.hits(5);
    EXPECT_TRUE(on(d, "despin_PulseResult", cdr_of<despin::PulseResult, despin::PulseResultPubSubType>(r), fx::kPulseScene).empty());
  }
  const auto marks = on(d, "despin_ScenarioAnnouncement", scenario_sample(1), fx::kPulseScene);
  ASSERT_EQ(marks.size(), n);
  for (std::uint64_t k = 1; k <= n; ++k)
    EXPECT_DOUBLE_EQ(marks[k - 1]["entities"][0]["spheres"][0]["pose"]["position"]["z"].get<double>(), 0.01 * k);
}

TEST(DerivedChannels, EventsAreLogged) {
  auto d = with_box();
  despin::ServiceStatus st;
  st.service_name("despin-twin");
  st.state(despin::SERVICE_RUNNING);
  const auto b = cdr_of<despin::ServiceStatus, despin::ServiceStatusPubSubType>(st);
  ASSERT_EQ(on(d, "despin_ServiceStatus", b, fx::kEvents).size(), 1u);
  EXPECT_TRUE(on(d, "despin_ServiceStatus", b, fx::kEvents).empty());  // a heartbeat without a change
  st.state(despin::SERVICE_FAILED);
  st.detail("tracer gone");
  const auto failed = on(d, "despin_ServiceStatus", cdr_of<despin::ServiceStatus, despin::ServiceStatusPubSubType>(st), fx::kEvents);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0]["level"], 4);
  EXPECT_EQ(failed[0]["message"], "despin-twin: RUNNING -> FAILED (tracer gone)");
  EXPECT_EQ(failed[0]["timestamp"]["sec"], 1700000000);
  EXPECT_EQ(failed[0]["timestamp"]["nsec"], 123456789);

  despin::OperatorAction a;
  a.time_utc_ns(1'800'000'000'000'000'001ULL);
  a.operator_name("alice \"ops\"");
  a.command(despin::RUN_PAUSE);
  a.accepted(false);
  a.reason("the run is paused already");
  const auto act = on(d, "despin_OperatorAction", cdr_of<despin::OperatorAction, despin::OperatorActionPubSubType>(a), fx::kEvents);
  ASSERT_EQ(act.size(), 1u);
  EXPECT_EQ(act[0]["level"], 3);
  EXPECT_EQ(act[0]["message"], "operator alice \"ops\": PAUSE refused: the run is paused already");
  EXPECT_EQ(act[0]["timestamp"]["nsec"], 1);

  despin::RunControl rc;
  rc.seq(1);
  rc.command(despin::RUN_START);
  rc.target_id("box");
  const auto start = on(d, "despin_RunControl", cdr_of<despin::RunControl, despin::RunControlPubSubType>(rc), fx::kEvents);
  ASSERT_EQ(start.size(), 1u);
  EXPECT_EQ(start[0]["message"], "run START (RunControl 1, target box)");
}

TEST(DerivedChannels, BadSamplesAreCountedNotThrown) {
  auto d = with_box();
  const std::vector<std::uint8_t> garbage = {0, 1, 0, 0, 7};
  EXPECT_TRUE(d.on_sample("despin_TwinState", garbage, 0).empty());
  EXPECT_TRUE(d.on_sample("despin_PulseResult", std::vector<std::uint8_t>{1, 2}, 0).empty());
  EXPECT_EQ(d.undecodable(), 2u);
  // A mesh that does not load: an error event, no scene, no pulse marks.
  fx::DerivedChannels broken([](const std::string&) -> fx::SceneMesh { throw std::runtime_error("mesh.obj: no faces"); });
  const auto out = broken.on_sample("despin_ScenarioAnnouncement", scenario_sample(5), 0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].channel, fx::kEvents);
  EXPECT_NE(out[0].json.find("no 3D scene: mesh.obj: no faces"), std::string::npos);
}

TEST(DerivedChannels, SchemasAreFoxglovesJsonSchemas) {
  for (const auto& c : fx::derived_channels()) {
    const json s = json::parse(c.schema);
    EXPECT_EQ(s["title"], c.schema_name);
    EXPECT_EQ(s["type"], "object");
  }
  EXPECT_TRUE(fx::derived_channels()[fx::kTargetScene].latched);
}

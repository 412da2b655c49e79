// Loading a scenario file: parse, apply overrides, fill defaults, validate, convert to SI.
//
// Nothing is half-applied: every check runs on a private copy and the LoadedScenario is built
// only when no problem was found; otherwise ScenarioError lists every problem, one per line.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "physics/beam.hpp"
#include "physics/material.hpp"
#include "physics/ou_process.hpp"
#include "physics/rigid_body.hpp"
#include "physics/units.hpp"
#include "scenario/material_library_loader.hpp"
#include "scenario/override.hpp"
#include "scenario/scenario.pb.h"
#include "scenario/scenario_error.hpp"

namespace despin::scenario {

struct LoadedScenario {
  Scenario proto;                    // defaults filled in, paths absolute, q/axis normalised
  std::string source_path;           // absolute path of the scenario file
  physics::MaterialLibrary materials;  // from proto.material_library_path()
  std::map<std::string, std::string> material_map;  // mesh material → library material

  physics::BeamConfig beam;          // from laser (SI; tabulated profile CSV loaded)
  double rep_rate_hz = 0.0;
  double efficiency_total = 0.0;

  double mass_kg = 0.0;
  bool inertia_from_mesh = false;    // true: inertia_B_kgm2 is zero, the mesh stage fills it
  Mat3 inertia_B_kgm2 = Mat3::Zero();
  Vec3 center_of_mass_B_m = Vec3::Zero();
  physics::RigidBodyState initial_state;  // q_BN and omega_BN_B [rad/s]

  Vec3 laser_position_N_m = Vec3::Zero();
  physics::OuConfig jitter_1;           // beam-frame e1 angle, sigma [rad]
  physics::OuConfig jitter_2;           // beam-frame e2 angle, sigma [rad]
  physics::OuConfig servicer_position;  // per axis of N, sigma [m]
  physics::OuConfig target_position;    // per axis of N, sigma [m]

  std::string hash;  // FNV-1a 64 (16 hex digits) of resolved_text()
};

// Throws ScenarioError (every problem, one per line) on any syntax, override or value problem.
LoadedScenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

// Protobuf text format of the resolved scenario (what actually runs; hashed into `hash`).
std::string resolved_text(const LoadedScenario& s);

// The body-to-inertial rotation for yaw (z), pitch (y), roll (x) in degrees, applied z-y-x:
// q_BN = Rz(yaw) · Ry(pitch) · Rx(roll), so v_N = q_BN * v_B.
Quat quat_from_euler_zyx_deg(double yaw_deg, double pitch_deg, double roll_deg);

}  // namespace despin::scenario

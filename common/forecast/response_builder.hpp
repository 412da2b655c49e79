// Builds a ResponseGrid from the real aim optimiser and tracer (docs/forecast.md):
// at every node the target is posed so the laser is seen along the node's view direction,
// the optimiser picks its aim exactly as in the pulse cycle, and the tracer fires the pulse
// (undisturbed: the nominal pointing the optimiser plans for). Deterministic: a node depends
// only on its pose, so the grid does not depend on how many threads build it.
//
// Pose of a node: q_BN takes v_B onto the unit laser direction in N and the part of z_B across
// v_B onto the part of z_N across the line of sight (roll 0). For a flat spin about z_B with L
// along z_N this is the attitude the spin itself produces. The roll about the line of sight
// turns the merit map's pixel grid (fixed in N) on the target, and the optimiser's choice with
// it: roll_model.hpp tabulates it.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "forecast/response_grid.hpp"
#include "forecast/spin_frame.hpp"
#include "optimise/aim_optimiser.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::forecast {

struct BuildContext {
  const trace::AblationTracer* tracer = nullptr;      // fires the chosen pulse
  Vec3 laser_position_N_m{-80.0, 0.0, 0.0};
  Vec3 omega_BN_B_rad_s = Vec3::Zero();  // body rates the merit sees (FOM terms wx, wy, wz)
  double roll_rad = 0.0;  // every node's pose turned by this about the line of sight (roll_model.hpp)
  // The frame the grid's view directions and the pose's roll are measured in (spin_frame.hpp):
  // the node's pose is that of S, q_SN = pose_for_view(view_S, ...); the response stays in B.
  SpinFrame frame;
};

// progress(done, total) after every node; may be empty.
using BuildProgress = std::function<void(uint64_t done, uint64_t total)>;

// The optimiser keeps state (its maps): one build at a time per optimiser. Throws
// std::invalid_argument for a missing tracer or a laser at the origin.
ResponseGrid build_response_grid(optimise::AimOptimiser& optimiser, const BuildContext& ctx,
                                 const ResponseGridSpec& spec, const BuildProgress& progress = {});
// The same on len(optimisers) threads (one optimiser each, all over the same scene and tracer):
// thread t fills the t-th contiguous share of the nodes. The grid is the same for any number of
// optimisers (a node depends only on its pose). progress is called under a lock.
ResponseGrid build_response_grid(const std::vector<optimise::AimOptimiser*>& optimisers, const BuildContext& ctx,
                                 const ResponseGridSpec& spec, const BuildProgress& progress = {});

// The pose the builder uses for a view direction (exposed for tests and the run loop).
Quat pose_for_view(const Vec3& view_B, const Vec3& laser_position_N_m);
// The same turned by roll_rad about the line of sight (target → laser, right-handed).
Quat pose_for_view(const Vec3& view_B, const Vec3& laser_position_N_m, double roll_rad);
// The roll of an attitude: q_BN = R(los, roll) · pose_for_view(q_BN⁻¹ los), in (−π, π].
double roll_about_line_of_sight(const Quat& q_BN, const Vec3& laser_position_N_m);

}  // namespace despin::forecast

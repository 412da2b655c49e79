#include "forecast/response_builder.hpp"

#include <cmath>
#include <stdexcept>

namespace despin::forecast {

namespace {

// Columns: a, the part of `up` across a (z, or x when a is along z), and a × that.
Mat3 view_triad(const Vec3& a, const Vec3& up) {
  Vec3 e = up - up.dot(a) * a;
  if (e.norm() < 1e-6) {
    const Vec3 alt = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e = alt - alt.dot(a) * a;
  }
  e.normalize();
  Mat3 m;
  m.col(0) = a;
  m.col(1) = e;
  m.col(2) = a.cross(e);
  return m;
}

}  // namespace

Quat pose_for_view(const Vec3& view_B, const Vec3& laser_position_N_m) {
  const double d = laser_position_N_m.norm();
  if (!(d > 0.0) || !std::isfinite(d)) {
    throw std::invalid_argument("forecast: laser position must be finite and away from the target's "
                                "centre of mass");
  }
  // q_BN · v_B = laser direction in N, and z_B's part across the line of sight goes to z_N's
  // (roll 0): a flat spin about z_B with L along z_N has roll 0 at every attitude. Singular
  // only for a view along ±z (then x takes z's place), not on a flat spin's equator.
  const Mat3 B = view_triad(view_B.normalized(), Vec3::UnitZ());
  const Mat3 N = view_triad(laser_position_N_m / d, Vec3::UnitZ());
  return Quat(Mat3(N * B.transpose())).normalized();
}

Quat pose_for_view(const Vec3& view_B, const Vec3& laser_position_N_m, double roll_rad) {
  const Quat base = pose_for_view(view_B, laser_position_N_m);
  if (roll_rad == 0.0) return base;
  return (Quat(Eigen::AngleAxisd(roll_rad, laser_position_N_m.normalized())) * base).normalized();
}

double roll_about_line_of_sight(const Quat& q_BN, const Vec3& laser_position_N_m) {
  const Vec3 los_N = laser_position_N_m.normalized();
  // q_BN · base⁻¹ maps los to itself: a rotation about los by the roll.
  const Quat d = q_BN * pose_for_view(q_BN.conjugate() * los_N, laser_position_N_m).conjugate();
  return std::remainder(2.0 * std::atan2(d.vec().dot(los_N), d.w()), 2.0 * units::kPi);
}

ResponseGrid build_response_grid(optimise::AimOptimiser& optimiser, const BuildContext& ctx,
                                 const ResponseGridSpec& spec, const BuildProgress& progress) {
  if (ctx.tracer == nullptr) throw std::invalid_argument("forecast: build_response_grid needs a tracer");
  ResponseGrid grid(spec);
  const uint64_t total = grid.size();
  uint64_t done = 0;
  optimiser.reset();
  for (int j = 0; j < spec.elevation_nodes; ++j) {
    for (int i = 0; i < spec.azimuth_nodes; ++i) {
      const Quat q_BN = pose_for_view(grid.view_B(i, j), ctx.laser_position_N_m, ctx.roll_rad);
      const optimise::AimDecision aim =
          optimiser.step({done, q_BN, ctx.omega_BN_B_rad_s, ctx.laser_position_N_m});
      PulseResponse& r = grid.node(i, j);
      if (!aim.hold_fire) {
        trace::PulseInput in;
        in.q_BN = q_BN;
        in.laser_position_N_m = ctx.laser_position_N_m;
        in.aim_dir_N = aim.aim_dir_N;
        const trace::PulseOutput out = ctx.tracer->fire(in);
        r.delta_L_B_kgm2_s = out.delta_L_B_kgm2_s;
        r.delta_p_B_Ns = out.delta_p_B_Ns;
        r.energy_on_target_J = out.energy_on_target_J;
        r.energy_restricted_J = out.energy_restricted_J;
        r.fired = 1.0;
      }
      ++done;
      if (progress) progress(done, total);
    }
  }
  return grid;
}

}  // namespace despin::forecast

#include "forecast/response_builder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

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

namespace {

// Node (i, j) of `grid`: the optimiser's aim at the node's pose and the pulse it fires.
void fill_node(optimise::AimOptimiser& optimiser, const BuildContext& ctx, ResponseGrid& grid, int i, int j,
               uint64_t seq) {
  const Quat q_BN = ctx.frame.attitude_BN(pose_for_view(grid.view_B(i, j), ctx.laser_position_N_m, ctx.roll_rad));
  const optimise::AimDecision aim = optimiser.step({seq, q_BN, ctx.omega_BN_B_rad_s, ctx.laser_position_N_m});
  PulseResponse& r = grid.node(i, j);
  if (aim.hold_fire) return;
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

}  // namespace

ResponseGrid build_response_grid(optimise::AimOptimiser& optimiser, const BuildContext& ctx,
                                 const ResponseGridSpec& spec, const BuildProgress& progress) {
  return build_response_grid(std::vector<optimise::AimOptimiser*>{&optimiser}, ctx, spec, progress);
}

ResponseGrid build_response_grid(const std::vector<optimise::AimOptimiser*>& optimisers, const BuildContext& ctx,
                                 const ResponseGridSpec& spec, const BuildProgress& progress) {
  if (ctx.tracer == nullptr) throw std::invalid_argument("forecast: build_response_grid needs a tracer");
  if (optimisers.empty() || std::find(optimisers.begin(), optimisers.end(), nullptr) != optimisers.end()) {
    throw std::invalid_argument("forecast: build_response_grid needs at least one optimiser, none null");
  }
  ResponseGrid grid(spec);
  const uint64_t total = grid.size();
  const uint64_t n_az = static_cast<uint64_t>(spec.azimuth_nodes);
  std::atomic<uint64_t> done{0};
  std::mutex progress_mutex;
  std::exception_ptr error;
  std::mutex error_mutex;
  // Thread t fills the nodes [t·total/T, (t+1)·total/T) in index order with optimiser t. A node
  // depends only on its pose (the optimiser's maps are scratch, rewritten every step), so the
  // grid is the same for any T.
  auto work = [&](size_t t) {
    try {
      optimise::AimOptimiser& opt = *optimisers[t];
      opt.reset();
      const uint64_t T = optimisers.size(), lo = t * total / T, hi = (t + 1) * total / T;
      for (uint64_t n = lo; n < hi; ++n) {
        fill_node(opt, ctx, grid, static_cast<int>(n % n_az), static_cast<int>(n / n_az), n);
        const uint64_t d = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          progress(d, total);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (size_t t = 1; t < optimisers.size(); ++t) threads.emplace_back(work, t);
  work(0);
  for (std::thread& th : threads) th.join();
  if (error) std::rethrow_exception(error);
  return grid;
}

}  // namespace despin::forecast

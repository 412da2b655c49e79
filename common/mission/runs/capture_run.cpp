#include "mission/runs/capture_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mission/runs/inproc_run.hpp"
#include "mission/runs/run_stopped.hpp"

namespace despin::mission {
namespace {

constexpr double kDeg = 180.0 / M_PI;

void add(CaptureResult& out, const PulseRecord& r) {
  if (r.held) {
    ++out.pulses_held;
  } else {
    ++out.pulses_fired;
  }
  out.energy_fired_J += r.energy_fired_J;
  out.energy_on_target_J += r.energy_on_target_J;
  out.energy_restricted_J += r.energy_restricted_J;
  out.energy_missed_J += r.energy_missed_J;
  out.energy_clipped_J += r.energy_clipped_J;
  out.delta_L_N_kgm2_s += r.delta_L_N_kgm2_s;
}

}  // namespace

CaptureResult run_until_capture(TwinCore& twin, PulseSource& source, const scenario::LoadedScenario& scn,
                                const CaptureOptions& o) {
  if (!(o.stall_window_s > 0.0)) throw std::invalid_argument("capture run: stall_window_s must be > 0");
  CaptureResult out;
  const TwinState s0 = twin.state();
  out.summary_inputs = initial_summary_inputs(scn, o.stop, s0);
  const double dt_s = 1.0 / scn.rep_rate_hz;
  const double w0 = s0.omega_BN_B_rad_s.norm();
  const Vec3 spin_axis_B = w0 > 0.0 ? Vec3(s0.omega_BN_B_rad_s / w0) : Vec3::UnitZ();
  const double L0 = s0.L_N_kgm2_s.norm();
  const double L_capture = w0 > 0.0 ? L0 * o.stop.capture_rate_rad_s / w0 : 0.0;
  const double needed = std::max(L0 - L_capture, 1e-300);
  auto transverse_deg_s = [&](const Vec3& w) { return (w - w.dot(spin_axis_B) * spin_axis_B).norm() * kDeg; };

  double angle_rad = 0.0, next_revolution_rad = 0.0;
  double stall_t_s = 0.0, stall_L = L0;
  size_t next_window = 0;
  uint64_t k = 0;
  out.stop_reason = "mission_time_limit";
  // A stop inside a pulse (runs/run_stopped.hpp): the run ends before that pulse.
  auto stopped = [&](const RunStopped& e) {
    out.stop_reason = e.reason();
    out.complete = e.reason() != "interrupted";
    out.stop_detail = e.what();
  };
  auto progress = [&](const TwinState& s) {
    if (!o.progress) return;
    const double f_L = (L0 - s.L_N_kgm2_s.norm()) / needed;
    const double f_t = o.stop.max_pulses > 0 ? static_cast<double>(k) / o.stop.max_pulses : 1.0;
    o.progress({k, s.t_s, s.omega_BN_B_rad_s.norm() * kDeg, std::clamp(std::max(f_L, f_t), 0.0, 1.0)});
  };
  for (; k < o.stop.max_pulses; ++k) {
    const TwinState s = twin.state();
    const double rate = s.omega_BN_B_rad_s.norm();
    if (rate < o.stop.capture_rate_rad_s) {
      out.stop_reason = "captured";
      out.captured = true;
      break;
    }
    if ((k & 1023) == 0 && o.stop_requested != nullptr && o.stop_requested->load()) {
      out.stop_reason = "interrupted";
      out.complete = false;
      break;
    }
    const double L = s.L_N_kgm2_s.norm();
    bool window_ran = false;
    try {
      while (next_window < o.window_fractions.size() && (L0 - L) / needed >= o.window_fractions[next_window]) {
        if (o.on_window) o.on_window(s);
        ++next_window;
        window_ran = true;
      }
    } catch (const RunStopped& e) {
      stopped(e);
      break;
    }
    if (window_ran && o.stop_requested != nullptr && o.stop_requested->load()) {  // Ctrl-C during a window
      stopped(RunStopped("interrupted", "interrupted"));
      break;
    }
    const bool starts_revolution = angle_rad >= next_revolution_rad;
    if (starts_revolution && out.revolutions > 0 && s.t_s - stall_t_s >= o.stall_window_s) {
      if (L >= stall_L * (1.0 - 1e-9)) {  // round-off of a torque-free |L| is not a decrease
        out.stop_reason = "spin_not_decreasing";
        break;
      }
      stall_t_s = s.t_s;
      stall_L = L;
    }
    PulseRecord r;
    try {
      r = source.pulse(s);  // may build a cell of the model
    } catch (const RunStopped& e) {
      stopped(e);
      break;
    }
    add(out, r);
    out.max_transverse_rate_deg_s = std::max(out.max_transverse_rate_deg_s, transverse_deg_s(s.omega_BN_B_rad_s));
    if (starts_revolution) {
      next_revolution_rad += 2.0 * M_PI;
      ++out.revolutions;
      out.curve.push_back({s.t_s, rate * kDeg, transverse_deg_s(s.omega_BN_B_rad_s)});
      if (o.on_revolution) o.on_revolution(r);
      if (out.revolutions == 2 && out.first_revolution_s == 0.0) out.first_revolution_s = s.t_s;
    }
    if (out.revolutions == 1) {
      out.first_revolution_delta_L_N_kgm2_s += r.delta_L_N_kgm2_s;
      out.first_revolution_energy_on_target_J += r.energy_on_target_J;
    }
    if (o.on_pulse) o.on_pulse(r);
    twin.step(r.delta_L_N_kgm2_s);
    angle_rad += rate * dt_s;
    if ((k & 4095) == 4095) progress(twin.state());
  }
  const TwinState end = twin.state();
  out.pulses = k;
  out.sim_time_s = static_cast<double>(k) * dt_s;
  if (out.first_revolution_s == 0.0) out.first_revolution_s = out.sim_time_s;  // less than one revolution ran
  out.max_transverse_rate_deg_s = std::max(out.max_transverse_rate_deg_s, transverse_deg_s(end.omega_BN_B_rad_s));
  out.curve.push_back({end.t_s, end.omega_BN_B_rad_s.norm() * kDeg, transverse_deg_s(end.omega_BN_B_rad_s)});
  out.summary_inputs.final_omega_BN_B_rad_s = end.omega_BN_B_rad_s;
  out.summary_inputs.final_L_N_kgm2_s = end.L_N_kgm2_s;
  progress(end);
  return out;
}

}  // namespace despin::mission

// Scenario validation.
#include "scenario/scenario_validate.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <set>

#include "optimise/merit_expression.hpp"
#include "scenario/finite_check.hpp"
#include "scenario/material_library_loader.hpp"
#include "scenario/physical_bounds.hpp"
#include "scenario/profile_table.hpp"
#include "scenario/scenario_defaults.hpp"

namespace despin::scenario {
namespace {

namespace fs = std::filesystem;

// Range check for a proto3 field without presence: a 0 there usually means "not written".
void required(Problems& p, const std::string& path, double v, const Interval& range,
              const std::string& hint = "") {
  std::string h = hint;
  if (v == 0.0 && !range.contains(0.0)) h = h.empty() ? "unset?" : h + "; unset?";
  p.check_range(path, v, range, h);
}

double norm3(const Vector3& v) { return scaled_norm({v.x(), v.y(), v.z()}); }

bool all_finite(const Vector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

void check_file(Problems& p, const std::string& path_field, const std::string& resolved) {
  if (resolved.empty()) {
    p.add(path_field + ": empty; a file path is required");
    return;
  }
  std::error_code ec;
  if (!fs::exists(resolved, ec))
    p.add(path_field + " = '" + resolved + "': file not found (path resolved against the "
                                           "scenario file's directory)");
  else if (!fs::is_regular_file(resolved, ec))
    p.add(path_field + " = '" + resolved + "': not a regular file");
}

void check_inertia(Problems& p, const InertiaTensor& t,
                   const std::string& at = "target.inertia_B_kgm2") {
  const double v[6] = {t.ixx(), t.iyy(), t.izz(), t.ixy(), t.ixz(), t.iyz()};
  for (double x : v)
    if (!std::isfinite(x)) return;  // reported by the finiteness walk
  Mat3 I;
  I << t.ixx(), t.ixy(), t.ixz(), t.ixy(), t.iyy(), t.iyz(), t.ixz(), t.iyz(), t.izz();
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d e = es.eigenvalues();  // ascending
  auto tensor = [&] {
    return "(ixx " + format_number(t.ixx()) + ", iyy " + format_number(t.iyy()) + ", izz " +
           format_number(t.izz()) + ", ixy " + format_number(t.ixy()) + ", ixz " +
           format_number(t.ixz()) + ", iyz " + format_number(t.iyz()) + ") kg m^2";
  };
  if (!(e(0) > 0.0)) {
    p.add(at + " = " + tensor() + ": must be symmetric positive definite (principal moments " +
          format_number(e(0)) + ", " + format_number(e(1)) + ", " + format_number(e(2)) +
          " kg m^2)");
    return;
  }
  // Principal moments of a real body satisfy I_max <= I_mid + I_min (equality: a flat plate).
  const double slack = 1e-9 * e(2);
  if (e(2) > e(0) + e(1) + slack)
    p.add(at + " = " + tensor() + ": principal moments " + format_number(e(0)) + ", " +
          format_number(e(1)) + ", " + format_number(e(2)) +
          " kg m^2 violate the triangle inequality I_max <= I_mid + I_min (no real body has them)");
}

void check_target(const Target& t, Problems& p) {
  if (t.name().empty()) p.add("target.name: empty; the target needs a name (the DDS key target_id)");
  check_file(p, "target.mesh_path", t.mesh_path());
  required(p, "target.mesh_scale", t.mesh_scale(), positive());
  required(p, "target.mass_kg", t.mass_kg(), positive());
  switch (t.inertia_case()) {
    case Target::kInertiaBKgm2:
      check_inertia(p, t.inertia_b_kgm2());
      break;
    case Target::kInertiaFromMesh:
      if (!t.inertia_from_mesh())
        p.add("target.inertia_from_mesh = false: set inertia_B_kgm2 instead, or make it true");
      break;
    case Target::INERTIA_NOT_SET:
      p.add("target: no inertia; set inertia_B_kgm2 { ... } or inertia_from_mesh: true");
      break;
  }
  const Attitude& a = t.initial_attitude();
  if (a.has_q_bn()) {
    const auto& q = a.q_bn();
    const double n = scaled_norm({q.w(), q.x(), q.y(), q.z()});
    const bool finite = std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) &&
                        std::isfinite(q.z());  // else reported by the finiteness walk
    if (finite && !(std::abs(n - 1.0) <= limits::kQuaternionNormTolerance))
      p.add_value("target.initial_attitude.q_BN", n,
                  "quaternion norm must be within 1e-6 of 1 (it is normalised on load)");
  }
  if (t.has_spin()) {
    required(p, "target.spin.period_s", t.spin().period_s(), positive());
    if (all_finite(t.spin().axis_b()) && !(norm3(t.spin().axis_b()) > 0.0))
      p.add("target.spin.axis_B = (0, 0, 0): the spin axis must be non-zero");
  }
}

void check_laser(const Laser& l, Problems& p, ValidatedInputs& inputs) {
  required(p, "laser.wavelength_nm", l.wavelength_nm(), limits::kWavelength_nm);
  required(p, "laser.pulse_energy_J", l.pulse_energy_j(), limits::kPulseEnergy_J);
  required(p, "laser.pulse_length_ns", l.pulse_length_ns(), limits::kPulseLength_ns);
  required(p, "laser.rep_rate_hz", l.rep_rate_hz(), limits::kRepRate_hz);
  p.check_range("laser.m2", l.m2(), limits::kM2, "M^2 < 1 is below the diffraction limit");
  required(p, "laser.waist_radius_mm", l.waist_radius_mm(), limits::kWaistRadius_mm);
  required(p, "laser.focus_distance_m", l.focus_distance_m(), limits::kFocusDistance_m,
           l.focus_distance_m() <= 0.0 ? "focus behind the aperture" : "");
  required(p, "laser.aperture_radius_mm", l.aperture_radius_mm(), limits::kApertureRadius_mm);
  p.check_range("laser.rays_per_pulse", l.rays_per_pulse(), limits::kRaysPerPulse);
  required(p, "laser.efficiency_total", l.efficiency_total(), limits::kEfficiency);

  const BeamProfile& prof = l.profile();
  if (prof.kind() == PROFILE_SUPER_GAUSSIAN)
    p.check_range("laser.profile.super_gaussian_order", prof.super_gaussian_order(),
                  limits::kSuperGaussianOrder);
  if (prof.kind() == PROFILE_TABULATED) {
    const bool extent_ok =
        p.check_range("laser.profile.table_half_extent", prof.table_half_extent(), positive());
    const size_t before = p.size();
    check_file(p, "laser.profile.table_path", prof.table_path());
    if (p.size() == before && extent_ok)
      load_profile_table(prof.table_path(), prof.table_half_extent(), inputs.profile_table, p);
  }
}

// Parsed and test-evaluated here, at load, by the optimiser's own class (check = run).
void check_merit_expression(const std::string& expr, Problems& p) {
  try {
    optimise::MeritExpression compiled(expr);
  } catch (const std::invalid_argument& e) {
    std::string why = e.what();
    const std::string prefix = "merit expression: ";
    if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
    p.add("optimiser.merit_expression: " + why);
  }
}

void check_position_uncertainty(const std::string& at, const PositionUncertainty& u,
                                Problems& p) {
  p.check_range(at + ".sigma_m", u.sigma_m(), limits::kPositionSigma_m);
  p.check_range(at + ".tau_s", u.tau_s(), positive());
}

void check_materials(const Scenario& s, Problems& p, ValidatedInputs& inputs) {
  const size_t before = p.size();
  check_file(p, "material_library_path", s.material_library_path());
  if (p.size() != before) return;
  if (!load_material_library(s.material_library_path(), p, inputs.materials)) {
    p.add("material_library_path = '" + s.material_library_path() +
          "': the material library has the problems listed above");
    return;
  }
  const auto& lib = inputs.materials;
  auto known = [&] {
    std::string k;
    for (const auto& n : lib.names()) k += (k.empty() ? "" : ", ") + n;
    return k;
  };
  const Target& t = s.target();
  if (!t.default_material().empty() && !lib.contains(t.default_material()))
    p.add("target.default_material = '" + t.default_material() +
          "': unknown material; the library " + s.material_library_path() + " has: " + known());
  std::set<std::string> mesh_names;
  for (int i = 0; i < t.material_map_size(); ++i) {
    const auto& m = t.material_map(i);
    const std::string at = "target.material_map[" + std::to_string(i) + "]";
    if (m.mesh_material().empty()) p.add(at + ".mesh_material: empty");
    else if (!mesh_names.insert(m.mesh_material()).second)
      p.add(at + ".mesh_material = '" + m.mesh_material() + "': mapped more than once");
    if (!lib.contains(m.library_material()))
      p.add(at + ".library_material = '" + m.library_material() +
            "': unknown material; the library " + s.material_library_path() + " has: " + known());
  }
}

// Every stop condition ends within the mission-time limit.
void check_run(const Scenario& s, Problems& p) {
  const Run& r = s.run();
  const double f = s.laser().rep_rate_hz();
  const bool f_ok = limits::kRepRate_hz.contains(f);
  // At least one pulse interval (a shorter run fires nothing and reports zeros), at most the
  // mission-time limit.
  const Interval mission_s =
      f_ok ? closed(1.0 / f, limits::kMissionTime_s) : open_closed(0.0, limits::kMissionTime_s);
  const std::string mission_hint =
      f_ok ? std::string("one pulse interval at laser.rep_rate_hz = ") + format_number(f) +
                 " Hz to " + limits::kMissionTimeText
           : std::string(limits::kMissionTimeText);
  switch (r.stop_case()) {
    case Run::kPulses: {
      const double max_pulses = std::floor(limits::kMissionTime_s * (f_ok ? f : 1e5));
      if (r.pulses() == 0) {
        p.add("run.pulses = 0: allowed range [1, 2^64); at least one pulse");
      } else if (static_cast<double>(r.pulses()) > max_pulses) {
        p.add("run.pulses = " + std::to_string(r.pulses()) + ": allowed range [1, " +
              format_number(max_pulses) + "] (" + limits::kMissionTimeText +
              (f_ok ? " at laser.rep_rate_hz = " + format_number(f) + " Hz)" : ")"));
      }
      break;
    }
    case Run::kRevolutions:
      if (p.check_range("run.revolutions", r.revolutions(), positive())) {
        const double w = initial_rate_rad_s(s.target());
        if (w == 0.0) {
          p.add_value("run.revolutions", r.revolutions(),
                      "needs a spinning target, but the initial rate is zero");
        } else if (std::isfinite(w)) {
          const double rev_s = 2.0 * units::kPi / w;  // one revolution of the initial spin
          p.check_range("run.revolutions", r.revolutions(),
                        Interval{mission_s.lo / rev_s, mission_s.hi / rev_s, mission_s.lo_open, false},
                        mission_hint + ", at the initial rate " + format_number(w) + " rad/s");
        }
      }
      break;
    case Run::kDurationS:
      p.check_range("run.duration_s", r.duration_s(), mission_s, mission_hint);
      break;
    case Run::kUntilCapture:
      if (!r.until_capture()) p.add("run.until_capture = false: set a stop condition instead");
      break;
    case Run::STOP_NOT_SET:
      p.add("run: no stop condition; set one of pulses, revolutions, duration_s, until_capture");
      break;
  }
  p.check_range("run.time_scale", r.time_scale(), limits::kTimeScale);
  p.check_range("run.capture_rate_deg_s", r.capture_rate_deg_s(), positive());
  p.check_range("run.max_duration_s", r.max_duration_s(), mission_s, mission_hint);
}

// Beam-steering limits (issue 8); every field 0 = off.
void check_pointing(const Scenario& s, Problems& p) {
  const Pointing& pt = s.pointing();
  p.check_range("pointing.resolution_urad", pt.resolution_urad(), non_negative());
  p.check_range("pointing.max_slew_urad", pt.max_slew_urad(), non_negative());
  p.check_range("pointing.field_of_regard_deg", pt.field_of_regard_deg(), Interval{0.0, 90.0, false, true},
                "half-angle about the boresight; 0 = unlimited");
  const double focus = s.laser().focus_distance_m();
  if (std::isfinite(pt.range_error_m()) && std::isfinite(focus) && focus > 0.0 &&
      !(focus + pt.range_error_m() > 0.0))
    p.add_value("pointing.range_error_m", pt.range_error_m(),
                "laser.focus_distance_m + range_error_m must be > 0 (focus in front of the "
                "aperture); laser.focus_distance_m = " + format_number(focus) + " m");
}

// Resynchronisation (issue 7): only when the block is present.
void check_sensor_rate(Problems& p, const std::string& path, double rate_hz, double sigma,
                       const std::string& sigma_name, double latency_s, double rep_rate_hz) {
  const double f = std::isfinite(rep_rate_hz) && rep_rate_hz > 0.0 ? rep_rate_hz : 1e5;
  p.check_range(path + ".rate_hz", rate_hz, closed(0.0, f),
                "0 = off; sampled at pulse instants, so at most laser.rep_rate_hz");
  p.check_range(path + "." + sigma_name, sigma, non_negative());
  if (rate_hz > 0.0 && sigma == 0.0)
    p.add_value(path + "." + sigma_name, sigma, "must be > 0 when the sensor is on (rate_hz > 0)");
  p.check_range(path + ".latency_s", latency_s, non_negative());
}

void check_resync(const Scenario& s, Problems& p) {
  if (!s.has_resync()) return;
  const Resync& r = s.resync();
  const double f = s.laser().rep_rate_hz();
  check_sensor_rate(p, "resync.rate", r.rate().rate_hz(), r.rate().sigma_rad_s(), "sigma_rad_s",
                    r.rate().latency_s(), f);
  p.check_range("resync.rate.outlier_probability", r.rate().outlier_probability(),
                Interval{0.0, 1.0, false, true});
  p.check_range("resync.rate.outlier_sigma_multiple", r.rate().outlier_sigma_multiple(), non_negative());
  check_sensor_rate(p, "resync.attitude", r.attitude().rate_hz(), r.attitude().sigma_rad(), "sigma_rad",
                    r.attitude().latency_s(), f);
  check_sensor_rate(p, "resync.spin_period", r.spin_period().rate_hz(), r.spin_period().sigma_s(),
                    "sigma_s", r.spin_period().latency_s(), f);
  const PlantTruth& t = r.plant();
  p.check_range("resync.plant.coupling_scale", t.coupling_scale(), positive());
  p.check_range("resync.plant.inertia_scale", t.inertia_scale(), positive());
  if (t.has_inertia_b_kgm2()) check_inertia(p, t.inertia_b_kgm2(), "resync.plant.inertia_B_kgm2");
  p.check_range("resync.plant.initial_rate_error_fraction", t.initial_rate_error_fraction(),
                Interval{-1.0, 10.0, true, false});
  const Ekf& e = r.ekf();
  p.check_range("resync.ekf.sigma_attitude_rad", e.sigma_attitude_rad(), positive());
  p.check_range("resync.ekf.sigma_omega_rad_s", e.sigma_omega_rad_s(), positive());
  p.check_range("resync.ekf.sigma_coupling_scale", e.sigma_coupling_scale(), positive());
  p.check_range("resync.ekf.initial_coupling_scale", e.initial_coupling_scale(), positive());
  p.check_range("resync.ekf.q_attitude_rad_sqrt_s", e.q_attitude_rad_sqrt_s(), non_negative());
  p.check_range("resync.ekf.q_omega_rad_s_sqrt_s", e.q_omega_rad_s_sqrt_s(), non_negative());
  p.check_range("resync.ekf.q_coupling_scale_sqrt_s", e.q_coupling_scale_sqrt_s(), non_negative());
  p.check_range("resync.ekf.gate_probability", e.gate_probability(), Interval{0.0, 1.0, true, true});
  p.check_range("resync.ekf.history_s", e.history_s(), positive());
  if (!r.measurement_csv_path().empty())
    check_file(p, "resync.measurement_csv_path", r.measurement_csv_path());
}

// The operator console's alarm limits (docs/console.md, "Alarms").
void check_alarms(const Scenario& s, Problems& p) {
  const AlarmLimits& a = s.alarms();
  p.check_range("alarms.transverse_rate_deg_s", a.transverse_rate_deg_s(), closed(0.0, 360.0), "0 = off");
  p.check_range("alarms.deadline_misses", static_cast<double>(a.deadline_misses()), closed(0.0, 1e9),
                "misses per service in a run");
  p.check_range("alarms.silent_heartbeats", a.silent_heartbeats(), closed(1.0, 1000.0),
                "heartbeat periods of 0.25 s");
  p.check_range("alarms.recorder_drops", static_cast<double>(a.recorder_drops()), closed(0.0, 1e9),
                "samples; 0 = any drop raises");
  p.check_range("alarms.omega_rising_deg_s", a.omega_rising_deg_s(), closed(0.0, 360.0),
                "rise of |omega| over one revolution");
}

}  // namespace

bool validate_scenario(const Scenario& s, Problems& p, ValidatedInputs& inputs) {
  const size_t before = p.size();
  check_finite(s, "", p);
  check_target(s.target(), p);
  check_laser(s.laser(), p, inputs);

  const Vector3& pos = s.geometry().laser_position_n_m();
  if (all_finite(pos) && !(norm3(pos) > 0.0))
    p.add("geometry.laser_position_N_m = (0, 0, 0) m: the laser cannot sit at the target's "
          "centre of mass");

  const Jitter& j = s.jitter();
  p.check_range("jitter.angle_1.sigma_urad", j.angle_1().sigma_urad(), limits::kJitterSigma_urad);
  p.check_range("jitter.angle_1.tau_s", j.angle_1().tau_s(), positive());
  p.check_range("jitter.angle_2.sigma_urad", j.angle_2().sigma_urad(), limits::kJitterSigma_urad);
  p.check_range("jitter.angle_2.tau_s", j.angle_2().tau_s(), positive());
  if (j.has_time_step_s()) p.check_range("jitter.time_step_s", j.time_step_s(), positive());
  check_position_uncertainty("servicer_position", s.servicer_position(), p);
  check_position_uncertainty("target_position", s.target_position(), p);

  const Optimiser& o = s.optimiser();
  if (o.merit_expression().find_first_not_of(" \t\r\n") == std::string::npos)
    p.add("optimiser.merit_expression: empty; give a muParser expression, e.g. FOM_2 \"" + std::string(defaults::kMeritExpression) + "\"");
  else
    check_merit_expression(o.merit_expression(), p);
  p.check_range("optimiser.map_resolution", o.map_resolution(), limits::kMapResolution);
  p.check_range("optimiser.candidates", o.candidates(), limits::kCandidates);
  if (o.candidate_rays() != 0)
    p.check_range("optimiser.candidate_rays", o.candidate_rays(), limits::kRaysPerPulse,
                  "or 0 = rank the candidates with the pulse's own bundle");
  p.check_range("optimiser.erosion_jitter_multiple", o.erosion_jitter_multiple(), limits::kJitterMultiple);
  p.check_range("optimiser.lowpass_jitter_multiple", o.lowpass_jitter_multiple(), limits::kJitterMultiple);

  check_run(s, p);
  check_physical_bounds(s, p);
  check_pointing(s, p);
  check_resync(s, p);
  check_alarms(s, p);
  check_materials(s, p, inputs);
  return p.size() == before;
}

}  // namespace despin::scenario

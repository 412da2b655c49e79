// Scenario loading: the one place that turns a .pbtxt into the SI inputs of the cores.
#include "scenario/scenario_loader.hpp"

#include <google/protobuf/text_format.h>

#include <cfloat>
#include <cmath>

#include "scenario/fnv_hash.hpp"
#include "scenario/physical_bounds.hpp"
#include "scenario/scenario_defaults.hpp"
#include "scenario/scenario_validate.hpp"
#include "scenario/text_file.hpp"

namespace despin::scenario {
namespace {

Vec3 to_vec3(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

physics::ProfileKind to_profile_kind(ProfileKind k) {
  switch (k) {
    case PROFILE_TOP_HAT: return physics::ProfileKind::kTopHat;
    case PROFILE_SUPER_GAUSSIAN: return physics::ProfileKind::kSuperGaussian;
    case PROFILE_TABULATED: return physics::ProfileKind::kTabulated;
    default: return physics::ProfileKind::kGaussian;
  }
}

// Unit conversions divide by exact powers of ten, so e.g. 1064 nm becomes exactly the double
// nearest to 1064e-9 m.
physics::BeamConfig beam_config(const Laser& l, const physics::TabulatedProfile& table) {
  physics::BeamConfig b;
  b.wavelength_m = l.wavelength_nm() / 1e9;
  b.pulse_energy_J = l.pulse_energy_j();
  b.pulse_length_s = l.pulse_length_ns() / 1e9;
  b.m2 = l.m2();
  b.waist_radius_m = l.waist_radius_mm() / 1e3;
  b.focus_distance_m = l.focus_distance_m();
  b.aperture_radius_m = l.aperture_radius_mm() / 1e3;
  b.profile = to_profile_kind(l.profile().kind());
  if (l.profile().has_super_gaussian_order()) b.super_gaussian_order = l.profile().super_gaussian_order();
  if (l.profile().kind() == PROFILE_TABULATED) b.table = table;
  b.rays_per_pulse = l.rays_per_pulse();
  b.sampling = l.ray_sampling() == RAY_SAMPLING_EQUAL_ENERGY ? physics::RaySampling::kEqualEnergy
                                                             : physics::RaySampling::kEqualArea;
  return b;
}

// True when |norm − 1| is beyond round-off. Values already normalised are left alone, so
// loading a resolved scenario again reproduces it bit for bit (the hash is a fixed point).
bool needs_normalising(double norm) { return std::abs(norm - 1.0) > 4.0 * DBL_EPSILON; }

// Normalises q_BN and the spin axis in the resolved proto (validated to be non-degenerate).
void normalise_in_place(Target& t) {
  if (t.initial_attitude().has_q_bn()) {
    Quaternion* q = t.mutable_initial_attitude()->mutable_q_bn();
    // Validated to norm 1 ± 1e-6, so no component overflows here.
    Quat e(q->w(), q->x(), q->y(), q->z());
    if (needs_normalising(e.norm())) {
      e.normalize();
      q->set_w(e.w());
      q->set_x(e.x());
      q->set_y(e.y());
      q->set_z(e.z());
    }
  }
  if (t.has_spin()) {
    Vector3* a = t.mutable_spin()->mutable_axis_b();
    const Vec3 v = to_vec3(*a);
    if (needs_normalising(scaled_norm({v.x(), v.y(), v.z()}))) {
      // Scaled by the largest component first: 1e300 or 1e-300 components neither overflow
      // to an infinite norm (a zero axis) nor underflow to a zero one.
      const Vec3 n = (v / v.cwiseAbs().maxCoeff()).normalized();
      a->set_x(n.x());
      a->set_y(n.y());
      a->set_z(n.z());
    }
  }
}

physics::OuConfig angle_ou(const JitterAngle& a, double dt_s) {
  return {a.sigma_urad() / 1e6, a.tau_s(), dt_s};
}

physics::OuConfig position_ou(const PositionUncertainty& u, double dt_s) {
  return {u.sigma_m(), u.tau_s(), dt_s};
}

}  // namespace

Quat quat_from_euler_zyx_deg(double yaw_deg, double pitch_deg, double roll_deg) {
  using Eigen::AngleAxisd;
  return Quat(AngleAxisd(units::deg_to_rad(yaw_deg), Vec3::UnitZ()) *
              AngleAxisd(units::deg_to_rad(pitch_deg), Vec3::UnitY()) *
              AngleAxisd(units::deg_to_rad(roll_deg), Vec3::UnitX()));
}

LoadedScenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  const std::string source = absolute_path(path);
  Problems problems(source);

  std::string text;
  Scenario proto;
  if (!read_text_file(source, text, problems) || !parse_text_format(text, proto, problems))
    problems.raise();  // a half-parsed message is not worth validating

  for (const Override& ov : overrides) apply_override(proto, ov, problems);
  fill_defaults(proto, source);
  ValidatedInputs inputs;
  validate_scenario(proto, problems, inputs);
  problems.raise_if_any();

  // Everything below runs on validated data only.
  LoadedScenario out;
  normalise_in_place(*proto.mutable_target());
  out.source_path = source;
  out.materials = std::move(inputs.materials);

  const Laser& l = proto.laser();
  out.beam = beam_config(l, inputs.profile_table);
  out.rep_rate_hz = l.rep_rate_hz();
  out.efficiency_total = l.efficiency_total();

  const Target& t = proto.target();
  for (const auto& m : t.material_map()) out.material_map[m.mesh_material()] = m.library_material();
  out.mass_kg = t.mass_kg();
  out.inertia_from_mesh = t.inertia_case() == Target::kInertiaFromMesh;
  if (!out.inertia_from_mesh) {
    const auto& i = t.inertia_b_kgm2();
    out.inertia_B_kgm2 << i.ixx(), i.ixy(), i.ixz(), i.ixy(), i.iyy(), i.iyz(), i.ixz(), i.iyz(),
        i.izz();
  }
  out.center_of_mass_B_m = to_vec3(t.center_of_mass_b_m());

  const Attitude& a = t.initial_attitude();
  if (a.has_q_bn()) {
    out.initial_state.q_BN = Quat(a.q_bn().w(), a.q_bn().x(), a.q_bn().y(), a.q_bn().z());
  } else {
    const auto& e = a.euler_zyx_deg();
    out.initial_state.q_BN = quat_from_euler_zyx_deg(e.z(), e.y(), e.x());  // z yaw, y pitch, x roll
  }
  if (t.has_spin()) {
    out.initial_state.omega_BN_B =
        (2.0 * units::kPi / t.spin().period_s()) * to_vec3(t.spin().axis_b());
  } else {
    out.initial_state.omega_BN_B = to_vec3(t.omega_bn_b_rad_s());
  }

  out.laser_position_N_m = to_vec3(proto.geometry().laser_position_n_m());
  const double dt = proto.jitter().time_step_s();
  out.jitter_1 = angle_ou(proto.jitter().angle_1(), dt);
  out.jitter_2 = angle_ou(proto.jitter().angle_2(), dt);
  out.servicer_position = position_ou(proto.servicer_position(), dt);
  out.target_position = position_ou(proto.target_position(), dt);

  out.proto = std::move(proto);
  out.hash = fnv1a_64_hex(resolved_text(out));
  return out;
}

std::string resolved_text(const LoadedScenario& s) {
  // UTF-8 kept as is (descriptions use §, µ, ²), so the text stays readable.
  google::protobuf::TextFormat::Printer printer;
  printer.SetUseUtf8StringEscaping(true);
  std::string text;
  printer.PrintToString(s.proto, &text);
  return text;
}

}  // namespace despin::scenario

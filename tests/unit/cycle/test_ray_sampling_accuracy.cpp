// Ray samplings against a 200 000-ray reference on the real DMSP target: the aims are the
// optimiser's candidates over one revolution (face interiors, edges, restricted strips),
// where the full beam's impulse is what decides the aim. The claim docs/performance.md
// makes: equal-energy sampling with 8 000 rays is at least as accurate as the equal-area
// (reference) sampling with 20 000 rays, for ΔL, Δp and the energy on target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mission/runs/inproc_run.hpp"
#include "optimise/map_filters.hpp"
#include "physics/beam_sampling.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

struct Aim {
  Quat q_BN;
  Vec3 dir_N;
};

// The 8 best map pixels (the optimiser's candidates) at 16 attitudes of one revolution.
std::vector<Aim> candidate_aims(const scenario::LoadedScenario& scn, const mission::TargetModel& m) {
  mission::TwinCore twin(mission::twin_config(scn, m));
  optimise::AimOptimiser opt(m.scene(), scn.materials, m.tracer(), mission::optimiser_config(scn));
  std::vector<Aim> aims;
  for (int k = 0; k < 380; ++k) {
    const mission::TwinState s = twin.state();
    if (k % 24 == 0) {
      opt.step({s.seq, s.q_BN, s.omega_BN_B_rad_s, scn.laser_position_N_m});
      const auto& maps = opt.maps();
      for (int c : optimise::select_candidates(maps.merit, maps.valid, maps.n, 8, 2)) {
        aims.push_back({s.q_BN, maps.direction_N(c % maps.n, c / maps.n)});
      }
    }
    twin.step(Vec3::Zero());
  }
  return aims;
}

struct Errors {
  double rms_L = 0, max_L = 0, rms_p = 0, max_p = 0, rms_E = 0, max_E = 0;
};

std::vector<trace::PulseOutput> fire_all(const scenario::LoadedScenario& scn,
                                         const mission::TargetModel& m, const std::vector<Aim>& aims,
                                         int rays, physics::RaySampling sampling) {
  physics::BeamConfig b = scn.beam;
  b.rays_per_pulse = rays;
  b.sampling = sampling;
  const trace::AblationTracer tracer(m.scene(), scn.materials, b);
  std::vector<trace::PulseOutput> out;
  for (const Aim& a : aims) {
    trace::PulseInput in;
    in.q_BN = a.q_BN;
    in.laser_position_N_m = scn.laser_position_N_m;
    in.aim_dir_N = a.dir_N;
    out.push_back(tracer.fire(in));
  }
  return out;
}

// Errors per aim against the reference, in units of the reference's RMS |ΔL|, RMS |Δp| and
// the pulse energy (a relative error per aim would blow up where ΔL nearly vanishes).
Errors errors(const std::vector<trace::PulseOutput>& ref, const std::vector<trace::PulseOutput>& t) {
  double sL = 0, sp = 0;
  for (const auto& r : ref) {
    sL += r.delta_L_B_kgm2_s.squaredNorm();
    sp += r.delta_p_B_Ns.squaredNorm();
  }
  const double n = static_cast<double>(ref.size());
  const double scale_L = std::sqrt(sL / n), scale_p = std::sqrt(sp / n);
  Errors e;
  for (size_t i = 0; i < ref.size(); ++i) {
    const double eL = (t[i].delta_L_B_kgm2_s - ref[i].delta_L_B_kgm2_s).norm() / scale_L;
    const double ep = (t[i].delta_p_B_Ns - ref[i].delta_p_B_Ns).norm() / scale_p;
    const double eE = std::abs(t[i].energy_on_target_J - ref[i].energy_on_target_J) /
                      ref[i].energy_fired_J;
    e.rms_L += eL * eL, e.rms_p += ep * ep, e.rms_E += eE * eE;
    e.max_L = std::max(e.max_L, eL), e.max_p = std::max(e.max_p, ep), e.max_E = std::max(e.max_E, eE);
  }
  e.rms_L = std::sqrt(e.rms_L / n), e.rms_p = std::sqrt(e.rms_p / n), e.rms_E = std::sqrt(e.rms_E / n);
  return e;
}

std::string show(const Errors& e) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "dL rms %.2e max %.2e | dp rms %.2e max %.2e | E rms %.2e max %.2e",
                e.rms_L, e.max_L, e.rms_p, e.max_p, e.rms_E, e.max_E);
  return buf;
}

}  // namespace

// Measured (docs/performance.md): 20 000 equal-area rays ΔL rms 3.3e-8 / max 1.5e-7, energy
// rms 1.6e-5 / max 1.1e-4; 8 000 equal-energy rays 1.9e-8 / 8.0e-8 and 3.8e-6 / 2.6e-5.
TEST(RaySampling, EqualEnergy8000IsAtLeastAsAccurateAsEqualArea20000) {
  const scenario::LoadedScenario scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel model(scn);
  const std::vector<Aim> aims = candidate_aims(scn, model);
  ASSERT_GE(aims.size(), 100u);
  const auto ref = fire_all(scn, model, aims, 200000, physics::RaySampling::kEqualArea);
  const Errors area = errors(ref, fire_all(scn, model, aims, 20000, physics::RaySampling::kEqualArea));
  const Errors energy = errors(ref, fire_all(scn, model, aims, 8000, physics::RaySampling::kEqualEnergy));
  RecordProperty("equal_area_20000", show(area));
  RecordProperty("equal_energy_8000", show(energy));
  EXPECT_LE(energy.rms_L, area.rms_L);
  EXPECT_LE(energy.max_L, area.max_L);
  EXPECT_LE(energy.rms_p, area.rms_p);
  EXPECT_LE(energy.max_p, area.max_p);
  EXPECT_LE(energy.rms_E, area.rms_E);
  EXPECT_LE(energy.max_E, area.max_E);
  // The fast cycle's screening beam (1 000 equal-energy rays) only ranks the candidates: its
  // ΔL error must stay far below the 1 % per revolution the fast cycle is held to (measured
  // 6.7e-7 rms, 2.4e-6 max of the RMS |ΔL|).
  const Errors screen = errors(ref, fire_all(scn, model, aims, 1000, physics::RaySampling::kEqualEnergy));
  RecordProperty("equal_energy_1000", show(screen));
  EXPECT_LT(screen.rms_L, 1e-5);
  EXPECT_LT(screen.max_L, 1e-4);
}

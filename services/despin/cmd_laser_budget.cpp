// despin laser-budget: the paper's §3 calculator (Eqs. 3, 4).
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "physics/laser_budget.hpp"

namespace despin::cli {

namespace {
struct LaserBudgetArgs {
  physics::LaserBudgetInput in;
  double wavelength_nm = 1064.0;
  std::string scenario_path;
  bool json = false;
};
}  // namespace

void add_laser_budget_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<LaserBudgetArgs>();
  auto* cmd = app.add_subcommand("laser-budget",
                                 "spot size, divergence and aperture for ablation (paper §3)");
  cmd->add_option("--pulse-energy-J", a->in.pulse_energy_J, "pulse energy E_p [J]")->capture_default_str();
  cmd->add_option("--threshold-J-cm2", a->in.threshold_fluence_J_cm2, "ablation threshold Φ_th [J/cm²]")->capture_default_str();
  cmd->add_option("--incidence-deg", a->in.incidence_deg, "incidence angle i [deg]")->capture_default_str();
  cmd->add_option("--target-fluence-J-cm2", a->in.target_fluence_J_cm2, "wanted fluence [J/cm²] (c_m peak)")->capture_default_str();
  cmd->add_option("--wavelength-nm", a->wavelength_nm, "wavelength λ [nm]")->capture_default_str();
  cmd->add_option("--m2", a->in.m2, "beam quality M² for the divergence")->capture_default_str();
  cmd->add_option("--m2-aperture", a->in.m2_aperture, "beam quality M² for the aperture beam radius")->capture_default_str();
  cmd->add_option("--distance-m", a->in.distance_m, "aperture-to-target (focus) distance [m]")->capture_default_str();
  cmd->add_option("--scenario", a->scenario_path,
                  "take E_p, λ, M² and distance from a scenario's laser (flags given later still win)");
  cmd->add_flag("--json", a->json, "print a JSON object");
  cmd->callback([a, cmd, &run] {
    run = [a, cmd] {
      return guarded("laser-budget", [&] {
        physics::LaserBudgetInput in = a->in;
        in.wavelength_m = a->wavelength_nm * 1e-9;
        if (!a->scenario_path.empty()) {
          const auto scn = scenario::load_scenario(a->scenario_path);
          if (cmd->count("--pulse-energy-J") == 0) in.pulse_energy_J = scn.beam.pulse_energy_J;
          if (cmd->count("--wavelength-nm") == 0) in.wavelength_m = scn.beam.wavelength_m;
          if (cmd->count("--m2") == 0) in.m2 = scn.beam.m2;
          if (cmd->count("--distance-m") == 0) in.distance_m = scn.beam.focus_distance_m;
        }
        const physics::LaserBudget b = physics::compute_laser_budget(in);
        if (a->json) {
          nlohmann::json j{
              {"spot_radius_threshold_normal_mm", b.spot_radius_threshold_normal_mm},
              {"spot_radius_threshold_incidence_mm", b.spot_radius_threshold_incidence_mm},
              {"waist_for_fluence_mm", b.waist_for_fluence_mm},
              {"divergence_mrad", b.divergence_mrad},
              {"aperture_beam_radius_mm", b.aperture_beam_radius_mm},
              {"rayleigh_range_m", b.rayleigh_range_m},
              {"peak_fluence_J_cm2", b.peak_fluence_J_cm2},
              {"inputs", {{"pulse_energy_J", in.pulse_energy_J},
                          {"threshold_fluence_J_cm2", in.threshold_fluence_J_cm2},
                          {"incidence_deg", in.incidence_deg},
                          {"target_fluence_J_cm2", in.target_fluence_J_cm2},
                          {"wavelength_nm", in.wavelength_m * 1e9},
                          {"m2", in.m2},
                          {"m2_aperture", in.m2_aperture},
                          {"distance_m", in.distance_m}}}};
          std::cout << j.dump(2) << std::endl;
          return 0;
        }
        std::printf("Laser budget (paper §3, Eqs. 3-4)\n");
        std::printf("  inputs: E_p %.4g J, Φ_th %.4g J/cm², i %.4g°, Φ_target %.4g J/cm², λ %.5g nm, M² %.3g (aperture M² %.3g), distance %.4g m\n",
                    in.pulse_energy_J, in.threshold_fluence_J_cm2, in.incidence_deg,
                    in.target_fluence_J_cm2, in.wavelength_m * 1e9, in.m2, in.m2_aperture, in.distance_m);
        std::printf("  %-46s %10.4g mm\n", "spot radius at threshold, normal incidence", b.spot_radius_threshold_normal_mm);
        std::printf("  %-46s %10.4g mm\n", "spot radius at threshold, at incidence", b.spot_radius_threshold_incidence_mm);
        std::printf("  %-46s %10.4g mm\n", "waist for the target fluence", b.waist_for_fluence_mm);
        std::printf("  %-46s %10.4g mrad\n", "divergence half-angle (M²)", b.divergence_mrad);
        std::printf("  %-46s %10.4g mm\n", "beam radius at the aperture (aperture M²)", b.aperture_beam_radius_mm);
        std::printf("  %-46s %10.4g m\n", "Rayleigh range (M²)", b.rayleigh_range_m);
        std::printf("  %-46s %10.4g J/cm²\n", "peak fluence at the waist 2E/(πw0²)", b.peak_fluence_J_cm2);
        return 0;
      });
    };
  });
}

}  // namespace despin::cli

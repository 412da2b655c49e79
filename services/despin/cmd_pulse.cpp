// despin pulse SCENARIO --aim-body X,Y,Z: one pulse at the scenario's initial state.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "mission/cores/target_model.hpp"

namespace despin::cli {

namespace {
struct PulseArgs {
  ScenarioArgs scenario;
  std::vector<double> aim_body_m;
  std::vector<double> attitude_deg;
  bool json = false;
};

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
}  // namespace

void add_pulse_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<PulseArgs>();
  auto* cmd = app.add_subcommand("pulse", "fire one pulse with the beam centre aimed at a body-frame point");
  a->scenario.add_to(*cmd);
  cmd->add_option("--aim-body", a->aim_body_m, "aim point in the body frame B [m], X,Y,Z")
      ->required()->expected(3)->delimiter(',');
  cmd->add_option("--attitude-deg", a->attitude_deg,
                  "target attitude as yaw,pitch,roll [deg] (z-y-x; default: the scenario's initial attitude)")
      ->expected(3)->delimiter(',');
  cmd->add_flag("--json", a->json, "print a JSON object");
  cmd->callback([a, &run] {
    run = [a] {
      return guarded("pulse", [&] {
        const auto scn = a->scenario.load();
        const mission::TargetModel model(scn);
        Quat q_BN = scn.initial_state.q_BN;
        if (a->attitude_deg.size() == 3) {
          const double d2r = M_PI / 180.0;
          q_BN = Eigen::AngleAxisd(a->attitude_deg[0] * d2r, Vec3::UnitZ()) *
                 Eigen::AngleAxisd(a->attitude_deg[1] * d2r, Vec3::UnitY()) *
                 Eigen::AngleAxisd(a->attitude_deg[2] * d2r, Vec3::UnitX());
        }
        const Vec3 aim_B(a->aim_body_m[0], a->aim_body_m[1], a->aim_body_m[2]);
        trace::PulseInput in;
        in.q_BN = q_BN;
        in.laser_position_N_m = scn.laser_position_N_m;
        const Vec3 to_aim = q_BN * aim_B - scn.laser_position_N_m;
        if (to_aim.norm() <= 0.0) throw std::invalid_argument("--aim-body: aim point coincides with the laser");
        in.aim_dir_N = to_aim.normalized();
        const trace::PulseOutput out = model.tracer().fire(in);
        if (a->json) {
          nlohmann::json j{{"delta_p_N_Ns", vec_json(out.delta_p_N_Ns)},
                           {"delta_p_B_Ns", vec_json(out.delta_p_B_Ns)},
                           {"delta_L_N_kgm2_s", vec_json(out.delta_L_N_kgm2_s)},
                           {"delta_L_B_kgm2_s", vec_json(out.delta_L_B_kgm2_s)},
                           {"energy_fired_J", out.energy_fired_J},
                           {"energy_on_target_J", out.energy_on_target_J},
                           {"energy_restricted_J", out.energy_restricted_J},
                           {"energy_missed_J", out.energy_missed_J},
                           {"energy_clipped_J", out.energy_clipped_J},
                           {"hits", out.hits},
                           {"peak_fluence_J_cm2", out.peak_fluence_J_cm2},
                           {"mean_cm_Ns_J", out.mean_cm_Ns_J}};
          std::cout << j.dump(2) << std::endl;
          return 0;
        }
        std::printf("One pulse on %s, beam centre aimed at B %s m\n", scn.proto.target().name().c_str(),
                    format_vec(aim_B, "%.4g").c_str());
        std::printf("  delta_p  N  %s N s\n", format_vec(out.delta_p_N_Ns).c_str());
        std::printf("  delta_L  N  %s kg m²/s\n", format_vec(out.delta_L_N_kgm2_s).c_str());
        std::printf("  delta_L  B  %s kg m²/s\n", format_vec(out.delta_L_B_kgm2_s).c_str());
        std::printf("  energy fired %.6g J = on target %.6g + restricted %.6g + missed %.6g + clipped %.6g\n",
                    out.energy_fired_J, out.energy_on_target_J, out.energy_restricted_J,
                    out.energy_missed_J, out.energy_clipped_J);
        std::printf("  hits %d rays, peak surface fluence %.4g J/cm², mean c_m %.4g µN s/J\n", out.hits,
                    out.peak_fluence_J_cm2, out.mean_cm_Ns_J * 1e6);
        return 0;
      });
    };
  });
}

}  // namespace despin::cli

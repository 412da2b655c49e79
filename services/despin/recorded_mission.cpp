#include "recorded_mission.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "mcap/despin_schemas.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "mission/outputs/mission_summary.hpp"
#include "mission/runs/pulse_join.hpp"
#include "wire/recorded_samples.hpp"
#include "wire/wire_convert.hpp"

namespace despin::ground {

RecordedMission mission_from_recording(const mcap::Reader& rec, const std::string& target_id) {
  return mission_from_recording(std::vector<const mcap::Reader*>{&rec}, target_id);
}

RecordedMission mission_from_recording(const std::vector<const mcap::Reader*>& files, const std::string& target_id) {
  RecordedMission out;
  out.target_id = target_id;
  // A recording is joined like a live stream; one cut short ends at its last state.
  mission::PulseJoiner join({.lockstep = false, .allow_truncated = true});
  bool any_state = false;
  services::RecordedSampleHandlers on;
  on.state = [&](const despin::TwinState& s) {
    if (out.target_id.empty()) out.target_id = s.target_id();
    if (s.target_id() != out.target_id) return;
    ++out.twin_states;
    any_state = true;
    out.repeats += !join.add_state(services::from_wire(s), s.pulses_applied(), s.end_of_run());
  };
  on.aim = [&](const despin::AimCommand& a) {
    if (!out.target_id.empty() && a.target_id() != out.target_id) return;
    ++out.aim_commands;
    out.repeats += !join.add_aim(a.seq(), services::from_wire(a));
  };
  on.result = [&](const despin::PulseResult& p) {
    if (!out.target_id.empty() && p.target_id() != out.target_id) return;
    ++out.pulse_results;
    out.repeats += !join.add_result(p.seq(), services::from_wire(p), p.held());
  };
  on.scenario = [&](const despin::ScenarioAnnouncement& a) {
    if (out.target_id.empty() || a.target_id() == out.target_id) out.scenario_text = a.scenario_text();
  };
  on.forecast = [&](const despin::MissionForecast& f) {
    if (!out.target_id.empty() && f.target_id() != out.target_id) return;
    out.forecasts.push_back({f.seq(), f.t_s(), f.valid(), f.captured(), f.capture_time_s(), f.capture_time_sigma_s(),
                             f.time_to_capture_s(), f.energy_to_capture_J(), f.despin_rate_kgm2_s2(),
                             f.coupling_scale(), f.coupling_scale_sigma(), f.model_error(), f.L_kgm2_s(),
                             f.capture_L_kgm2_s(), f.accepted_measurements()});
  };
  for (const mcap::Reader* rec : files) services::for_each_recorded_sample(*rec, on);
  if (!any_state)
    throw std::runtime_error("report: the recording holds no " + mcap::despin_channel("TwinState", 0).topic +
                             (target_id.empty() ? std::string() : " of target " + target_id));
  mission::PulseJoiner::Joined j = join.join();
  out.records = std::move(j.records);
  out.initial_omega_BN_B_rad_s = j.first.omega_BN_B_rad_s;
  out.initial_L_N_kgm2_s = j.first.L_N_kgm2_s;
  out.final_omega_BN_B_rad_s = j.last.omega_BN_B_rad_s;
  out.final_L_N_kgm2_s = j.last.L_N_kgm2_s;
  out.deadline_misses = j.deadline_misses;
  out.truncated = j.truncated;
  return out;
}

void write_recorded_report(const RecordedMission& m, mission::SummaryInputs in, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  in.initial_omega_BN_B_rad_s = m.initial_omega_BN_B_rad_s;
  in.initial_L_N_kgm2_s = m.initial_L_N_kgm2_s;
  in.final_omega_BN_B_rad_s = m.final_omega_BN_B_rad_s;
  in.final_L_N_kgm2_s = m.final_L_N_kgm2_s;
  mission::write_pulses_csv(m.records, out_dir + "/pulses.csv");
  mission::write_summary_json(mission::to_json(mission::summarise(m.records, in)), out_dir + "/summary.json");
  mission::write_mission_plots(m.records, out_dir);
  if (!m.forecasts.empty()) write_forecast_csv(m.forecasts, out_dir + "/forecast.csv");
}

void write_forecast_csv(const std::vector<ForecastRow>& rows, const std::string& path) {
  std::ofstream f(path + ".tmp");
  f << "seq,t_s,valid,captured,capture_time_s,capture_time_sigma_s,time_to_capture_s,energy_to_capture_J,"
       "despin_rate_kgm2_s2,coupling_scale,coupling_scale_sigma,model_error,L_kgm2_s,capture_L_kgm2_s,"
       "accepted_measurements\n";
  f.precision(17);
  for (const ForecastRow& r : rows) {
    f << r.seq << ',' << r.t_s << ',' << r.valid << ',' << r.captured << ',' << r.capture_time_s << ','
      << r.capture_time_sigma_s << ',' << r.time_to_capture_s << ',' << r.energy_to_capture_J << ','
      << r.despin_rate_kgm2_s2 << ',' << r.coupling_scale << ',' << r.coupling_scale_sigma << ',' << r.model_error
      << ',' << r.L_kgm2_s << ',' << r.capture_L_kgm2_s << ',' << r.accepted_measurements << '\n';
  }
  f.close();
  if (!f) throw std::runtime_error("report: cannot write " + path);
  std::filesystem::rename(path + ".tmp", path);
}

}  // namespace despin::ground

#include "recorded_mission.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "despin.h"              // Fast DDS (fastddsgen) types: CDR decoding
#include "despinPubSubTypes.h"
#include "mcap/despin_schemas.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "mission/outputs/mission_summary.hpp"
#include "mission/runs/pulse_join.hpp"
#include "wire/wire_convert.hpp"

namespace despin::ground {
namespace {

template <class T, class PubSub>
T decode(const mcap::Message& m, const std::string& topic) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  PubSub type;
  T sample;
  if (!type.deserialize(&payload, &sample))
    throw std::runtime_error("report: " + topic + " message " + std::to_string(m.sequence) + " does not decode as CDR");
  return sample;
}

std::string dds_topic(std::string_view type) { return mcap::despin_channel(type, 0).topic; }

}  // namespace

RecordedMission mission_from_recording(const mcap::Reader& rec, const std::string& target_id) {
  RecordedMission out;
  out.target_id = target_id;
  // A recording is joined like a live stream; one cut short ends at its last state.
  mission::PulseJoiner join({.lockstep = false, .allow_truncated = true});
  bool any_state = false;
  rec.for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
    if (c.message_encoding != "cdr") return;
    if (c.topic == dds_topic("TwinState")) {
      auto s = decode<despin::TwinState, despin::TwinStatePubSubType>(m, c.topic);
      if (out.target_id.empty()) out.target_id = s.target_id();
      if (s.target_id() != out.target_id) return;
      ++out.twin_states;
      any_state = true;
      join.add_state(services::from_wire(s), s.pulses_applied(), s.end_of_run());
    } else if (c.topic == dds_topic("AimCommand")) {
      auto a = decode<despin::AimCommand, despin::AimCommandPubSubType>(m, c.topic);
      if (!out.target_id.empty() && a.target_id() != out.target_id) return;
      ++out.aim_commands;
      join.add_aim(a.seq(), services::from_wire(a));
    } else if (c.topic == dds_topic("PulseResult")) {
      auto p = decode<despin::PulseResult, despin::PulseResultPubSubType>(m, c.topic);
      if (!out.target_id.empty() && p.target_id() != out.target_id) return;
      ++out.pulse_results;
      join.add_result(p.seq(), services::from_wire(p), p.held());
    } else if (c.topic == dds_topic("MissionForecast")) {
      auto f = decode<despin::MissionForecast, despin::MissionForecastPubSubType>(m, c.topic);
      if (!out.target_id.empty() && f.target_id() != out.target_id) return;
      out.forecasts.push_back({f.seq(), f.t_s(), f.valid(), f.captured(), f.capture_time_s(), f.capture_time_sigma_s(),
                               f.time_to_capture_s(), f.energy_to_capture_J(), f.despin_rate_kgm2_s2(),
                               f.coupling_scale(), f.coupling_scale_sigma(), f.model_error(), f.L_kgm2_s(),
                               f.capture_L_kgm2_s(), f.accepted_measurements()});
    } else if (c.topic == dds_topic("ScenarioAnnouncement")) {
      auto a = decode<despin::ScenarioAnnouncement, despin::ScenarioAnnouncementPubSubType>(m, c.topic);
      if (out.target_id.empty() || a.target_id() == out.target_id) out.scenario_text = a.scenario_text();
    }
  });
  if (!any_state)
    throw std::runtime_error("report: the recording holds no " + dds_topic("TwinState") +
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

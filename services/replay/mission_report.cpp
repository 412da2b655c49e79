#include "mission_report.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "despin.h"              // Fast DDS (fastddsgen) types: CDR decoding
#include "despinPubSubTypes.h"
#include "mission/mission_outputs.hpp"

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

Vec3 vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

}  // namespace

RecordedMission mission_from_recording(const mcap::Reader& rec, const std::string& target_id) {
  RecordedMission out;
  out.target_id = target_id;
  std::map<std::uint64_t, despin::TwinState> states;
  std::map<std::uint64_t, despin::AimCommand> aims;
  std::map<std::uint64_t, despin::PulseResult> results;
  bool have_first = false;
  despin::TwinState last;
  rec.for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
    if (c.message_encoding != "cdr") return;
    if (c.topic == "despin_TwinState") {
      auto s = decode<despin::TwinState, despin::TwinStatePubSubType>(m, c.topic);
      if (out.target_id.empty()) out.target_id = s.target_id();
      if (s.target_id() != out.target_id) return;
      ++out.twin_states;
      if (!have_first) {
        out.initial_omega_BN_B_rad_s = vec(s.omega_BN_B_rad_s());
        out.initial_L_N_kgm2_s = vec(s.L_N_kgm2_s());
        have_first = true;
      }
      last = s;
      if (!s.end_of_run()) states.emplace(s.seq(), s);   // the first state of a seq is the one aimed at
    } else if (c.topic == "despin_AimCommand") {
      auto a = decode<despin::AimCommand, despin::AimCommandPubSubType>(m, c.topic);
      if (!out.target_id.empty() && a.target_id() != out.target_id) return;
      ++out.aim_commands;
      aims.emplace(a.seq(), a);
    } else if (c.topic == "despin_PulseResult") {
      auto p = decode<despin::PulseResult, despin::PulseResultPubSubType>(m, c.topic);
      if (!out.target_id.empty() && p.target_id() != out.target_id) return;
      ++out.pulse_results;
      results.emplace(p.seq(), p);
    } else if (c.topic == "despin_ScenarioAnnouncement") {
      auto a = decode<despin::ScenarioAnnouncement, despin::ScenarioAnnouncementPubSubType>(m, c.topic);
      if (out.target_id.empty() || a.target_id() == out.target_id) out.scenario_text = a.scenario_text();
    }
  });
  if (!have_first)
    throw std::runtime_error("report: the recording holds no despin_TwinState" +
                             (target_id.empty() ? std::string() : " of target " + target_id));
  out.final_omega_BN_B_rad_s = vec(last.omega_BN_B_rad_s());
  out.final_L_N_kgm2_s = vec(last.L_N_kgm2_s());

  // mission::make_record's mapping: state before the pulse, the aim, the result if fired.
  for (const auto& [seq, s] : states) {
    mission::PulseRecord r;
    r.seq = seq;
    r.t_s = s.t_s();
    r.omega_BN_B_rad_s = vec(s.omega_BN_B_rad_s());
    r.L_N_kgm2_s = vec(s.L_N_kgm2_s());
    auto a = aims.find(seq);
    auto p = results.find(seq);
    if (a == aims.end()) ++out.states_without_aim;
    const bool hold_fire = a == aims.end() || a->second.hold_fire();
    r.held = hold_fire || p == results.end() || p->second.held();
    if (a != aims.end()) {
      r.aim_dir_N = vec(a->second.aim_dir_N());
      r.aim_point_B_m = vec(a->second.aim_point_B_m());
    }
    if (p != results.end() && !r.held) {
      const auto& x = p->second;
      r.delta_L_N_kgm2_s = vec(x.delta_L_N_kgm2_s());
      r.delta_L_B_kgm2_s = vec(x.delta_L_B_kgm2_s());
      r.delta_p_N_Ns = vec(x.delta_p_N_Ns());
      r.energy_fired_J = x.energy_fired_J();
      r.energy_clipped_J = x.energy_clipped_J();
      r.energy_on_target_J = x.energy_on_target_J();
      r.energy_restricted_J = x.energy_restricted_J();
      r.energy_missed_J = x.energy_missed_J();
      r.hits = x.hits();
      r.peak_fluence_J_cm2 = x.peak_fluence_J_cm2();
      r.mean_cm_Ns_J = x.mean_cm_Ns_J();
    }
    // A state whose pulse result never came (the run ended first) is not a pulse.
    if (p == results.end() && !hold_fire) continue;
    out.records.push_back(r);
  }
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
}

}  // namespace despin::ground

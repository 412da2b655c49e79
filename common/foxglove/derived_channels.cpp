#include "foxglove/derived_channels.hpp"

#include <exception>

#include "foxglove_schemas.hpp"

namespace despin::foxglove {

const std::vector<DerivedChannel>& derived_channels() {
  static const std::vector<DerivedChannel> kChannels = {
      {"/despin/tf", "foxglove.FrameTransform", kFoxgloveFrameTransformSchema, false},
      {"/despin/scene/target", "foxglove.SceneUpdate", kFoxgloveSceneUpdateSchema, true},
      {"/despin/scene/pulse", "foxglove.SceneUpdate", kFoxgloveSceneUpdateSchema, false},
      {"/despin/log", "foxglove.Log", kFoxgloveLogSchema, false},
  };
  return kChannels;
}

bool is_derived_topic(std::string_view topic) {
  for (const auto& c : derived_channels())
    if (c.topic == topic) return true;
  return false;
}

std::vector<DerivedMessage> DerivedChannels::on_sample(std::string_view topic, Bytes cdr, std::uint64_t log_ns) {
  std::vector<DerivedMessage> out;
  try {
    if (topic == "despin_TwinState") {
      const StateFields s = decode_state(cdr);
      out.push_back({kFrames, frame_transform_json(s.t_s, s.q_BN_wxyz)});
    } else if (topic == "despin_AimCommand") {
      const AimFields a = decode_aim(cdr);
      aims_[a.seq] = a;
      trim_waiting();
      emit_ready(log_ns, out);
    } else if (topic == "despin_PulseResult") {
      const ResultFields r = decode_result(cdr);
      results_[r.seq] = {r, log_ns};
      trim_waiting();
      emit_ready(log_ns, out);
    } else if (topic == "despin_ScenarioAnnouncement") {
      on_scenario(cdr, log_ns, out);
    } else if (topic == "despin_ServiceStatus") {
      on_status(cdr, log_ns, out);
    } else if (topic == "despin_RunControl") {
      const RunControlFields c = decode_run_control(cdr);
      log(out, log_ns, LogLevel::Info,
          "run " + run_command_name(c.command) + " (RunControl " + std::to_string(c.seq) + ", target " + c.target_id + ")",
          "RunControl");
    } else if (topic == "despin_OperatorAction") {
      const OperatorActionFields a = decode_operator_action(cdr);
      log(out, a.time_utc_ns, a.accepted ? LogLevel::Info : LogLevel::Warning,
          "operator " + a.operator_name + ": " + run_command_name(a.command) +
              (a.accepted ? " accepted" : " refused: " + a.reason),
          "despin-console");
    }
  } catch (const std::exception&) {
    ++undecodable_;
  }
  return out;
}

void DerivedChannels::on_scenario(Bytes cdr, std::uint64_t log_ns, std::vector<DerivedMessage>& out) {
  const ScenarioFields s = decode_scenario(cdr);
  if (scenario_hash_ == s.scenario_hash) return;  // re-announced unchanged: the mesh stands
  scenario_hash_ = s.scenario_hash;
  hits_.clear();
  // A scene before this one: what still waits belongs to that run. None: the pulses that came
  // before their announcement (a reader that matched the scenario's writer late) are this run's.
  if (scene_) results_.clear();
  pulse_scenes_ = 0;
  try {
    scene_ = loader_(s.scenario_text);
  } catch (const std::exception& e) {
    scene_.reset();
    log(out, log_ns, LogLevel::Error, std::string("scenario of ") + s.target_id + ": no 3D scene: " + e.what(), "despin");
    return;
  }
  out.push_back({kTargetScene, target_scene_json(0.0, *scene_)});
  log(out, log_ns, LogLevel::Info,
      "scenario announced: target " + s.target_id + ", mesh of " + std::to_string(scene_->triangles.size()) + " triangles, " +
          std::to_string(scene_->material_names.size()) + " materials",
      "despin");
  emit_ready(log_ns, out);  // the pulses that waited for the scene
}

void DerivedChannels::trim_waiting() {
  // Without a scene every aim and result waits (bounded); with one, a result waits for its aim
  // a bounded time (emit_ready), and as many aims as results may wait are kept.
  const std::size_t keep = scene_ ? kMaxWaiting : kMaxBeforeScene;
  while (aims_.size() > keep) aims_.erase(aims_.begin());
  while (results_.size() > kMaxBeforeScene) results_.erase(results_.begin());
}

void DerivedChannels::emit_ready(std::uint64_t now_ns, std::vector<DerivedMessage>& out) {
  if (!scene_) return;  // nothing to place the marks in yet: they wait (trim_waiting)
  while (!results_.empty()) {
    const auto first = results_.begin();
    const auto aim = aims_.find(first->first);
    const bool waited_enough = now_ns >= first->second.arrived_ns + kAimWaitNs;
    if (aim == aims_.end() && results_.size() <= kMaxWaiting && !waited_enough) return;
    emit(first->second.fields, aim == aims_.end() ? nullptr : &aim->second, out);
    results_.erase(first);
  }
}

void DerivedChannels::emit(const ResultFields& r, const AimFields* aim, std::vector<DerivedMessage>& out) {
  PulseMarks m;
  m.t_s = r.t_s;
  if (aim && !aim->hold_fire && !r.held) {
    m.aimed = true;
    for (int i = 0; i < 3; ++i) m.aim_point_B_m[i] = aim->aim_point_B_m[i], m.aim_dir_N[i] = aim->aim_dir_N[i];
    if (r.hits > 0) {
      hits_.push_back(m.aim_point_B_m);
      if (hits_.size() > kRecentHits) hits_.pop_front();
    }
  }
  m.with_hits = pulse_scenes_++ % kHitsEvery == 0;
  if (m.with_hits) m.recent_hits_B_m.assign(hits_.begin(), hits_.end());
  out.push_back({kPulseScene, pulse_scene_json(m, *scene_)});
}

void DerivedChannels::on_status(Bytes cdr, std::uint64_t log_ns, std::vector<DerivedMessage>& out) {
  StatusFields s = decode_status(cdr);
  auto [it, fresh] = service_state_.emplace(s.service_name, s.state);
  if (!fresh && it->second == s.state) return;
  const std::string before = fresh ? "" : service_state_name(it->second) + " -> ";
  it->second = s.state;
  const bool failed = s.state == 5;  // SERVICE_FAILED
  std::string message = s.service_name + ": " + before + service_state_name(s.state);
  if (!s.detail.empty() && (failed || s.state == 4)) message += " (" + s.detail + ")";
  log(out, log_ns, failed ? LogLevel::Error : LogLevel::Info, message, s.service_name);
}

void DerivedChannels::log(std::vector<DerivedMessage>& out, std::uint64_t utc_ns, LogLevel level, const std::string& message,
                          const std::string& name) {
  out.push_back({kEvents, log_json(utc_ns, level, message, name)});
}

}  // namespace despin::foxglove

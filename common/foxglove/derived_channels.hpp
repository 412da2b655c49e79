// The derived channels for Foxglove's 3D and Log panels (docs/console.md, "Derived
// channels"): from the raw samples of despin's topics, in the order they arrive, the console
// (live and --mcap) and the recorder make the same four channels, encoding "json", schemas
// exactly @foxglove/schemas' JSON Schemas (schemaEncoding "jsonschema"):
//   /despin/tf            foxglove.FrameTransform  N -> B from each TwinState's q_BN
//   /despin/scene/target  foxglove.SceneUpdate     the target mesh by material, and the laser;
//                                                  once per announced scenario (latched)
//   /despin/scene/pulse   foxglove.SceneUpdate     per PulseResult: aim point, beam axis,
//                                                  recent hit points
//   /despin/log           foxglove.Log             run commands, operator actions, service
//                                                  state changes, the scenario and its mesh
// No DDS here; the mesh comes from a loader (scene_mesh.hpp in the programs, a fixed mesh in
// the tests). Pulse marks follow seq order (below). Not thread-safe: one caller at a time (the console's and the recorder's one
// taking/writing thread).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foxglove/despin_cdr.hpp"
#include "foxglove/foxglove_messages.hpp"

namespace despin::foxglove {

struct DerivedChannel {
  std::string_view topic;
  std::string_view schema_name;  // "foxglove.FrameTransform"
  std::string_view schema;       // the JSON Schema text
  bool latched;                  // a late subscriber must get the last message whatever its age
};
inline constexpr std::string_view kDerivedEncoding = "json";
inline constexpr std::string_view kDerivedSchemaEncoding = "jsonschema";
enum DerivedId : std::size_t { kFrames = 0, kTargetScene = 1, kPulseScene = 2, kEvents = 3, kDerivedCount = 4 };
// Index = DerivedId.
const std::vector<DerivedChannel>& derived_channels();
bool is_derived_topic(std::string_view topic);

struct DerivedMessage {
  std::size_t channel;  // DerivedId
  std::string json;
};

// Builds the scene of an announced scenario's text; throws with a message on failure.
using MeshLoader = std::function<SceneMesh(const std::string& scenario_text)>;

class DerivedChannels {
 public:
  static constexpr std::size_t kRecentHits = 32;
  // A result waits for its aim (below) until kMaxWaiting later results have arrived or it has
  // waited kAimWaitNs of log time: a reliable AimCommand lost on the way is repaired only at its
  // writer's next heartbeat (100 ms, deploy/dds), and until then the ones after it are held
  // back too; at a light run's ~1000 pulses/s that is ~100 results (8 were too few: unaimed
  // marks in integration_console_derived under ctest -j2).
  static constexpr std::size_t kMaxWaiting = 1024;
  static constexpr std::uint64_t kAimWaitNs = 1'000'000'000;
  // Results (and aims) kept while no scene is loaded: the pulses that arrive before their
  // ScenarioAnnouncement (a reader matched to its writer late) are placed once it comes.
  static constexpr std::size_t kMaxBeforeScene = 4096;
  // The recent hits go out with every kHitsEvery-th pulse scene (and the first): 32 spheres
  // are most of a pulse scene's bytes and JSON time (bench/console/bench_console_derived).
  static constexpr std::uint64_t kHitsEvery = 8;
  explicit DerivedChannels(MeshLoader loader) : loader_(std::move(loader)) {}

  // One raw sample (encapsulation header + XCDR1) of a despin topic, received at
  // log_time_ns (UTC). Returns what it derives (often nothing). Never throws: a sample that
  // does not decode is counted (undecodable()).
  std::vector<DerivedMessage> on_sample(std::string_view topic, Bytes cdr, std::uint64_t log_time_ns);

  std::uint64_t undecodable() const { return undecodable_; }
  // The loaded scene (after a ScenarioAnnouncement), if any.
  const std::optional<SceneMesh>& scene() const { return scene_; }

 private:
  void on_scenario(Bytes cdr, std::uint64_t log_ns, std::vector<DerivedMessage>& out);
  void emit_ready(std::uint64_t now_ns, std::vector<DerivedMessage>& out);
  void trim_waiting();
  void emit(const ResultFields& r, const AimFields* aim, std::vector<DerivedMessage>& out);
  void on_status(Bytes cdr, std::uint64_t log_ns, std::vector<DerivedMessage>& out);
  void log(std::vector<DerivedMessage>& out, std::uint64_t utc_ns, LogLevel level, const std::string& message,
           const std::string& name);

  MeshLoader loader_;
  std::optional<SceneMesh> scene_;
  std::optional<std::uint64_t> scenario_hash_;
  // Pulse marks go out in seq order once a result's aim is in: DDS delivers AimCommand k and
  // PulseResult k on different topics, in either order; a result waits for its aim a bounded
  // time (kMaxWaiting, kAimWaitNs: a lost aim must not stop the marks).
  struct WaitingResult {
    ResultFields fields;
    std::uint64_t arrived_ns;  // its log time
  };
  std::map<std::uint64_t, AimFields> aims_;          // by seq, the last few
  std::map<std::uint64_t, WaitingResult> results_;  // waiting for their aim, by seq
  std::deque<P3> hits_;
  std::uint64_t pulse_scenes_ = 0;
  std::map<std::string, std::uint32_t> service_state_;
  std::uint64_t undecodable_ = 0;
};

}  // namespace despin::foxglove

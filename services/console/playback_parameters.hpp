// Playback control of `despin-console --mcap` over the Foxglove WebSocket protocol's own
// parameters (capability "parameters": getParameters / setParameters, answered with
// parameterValues), so the page and Foxglove's Parameters panel drive it through the same
// WebSocket (docs/console.md, "Serving a recording"):
//   playback.paused      bool    set: pause / play
//   playback.rate        number  set: speed over the recorded pacing, >= 0 (0: as fast as possible)
//   playback.seek_s      number  set: go to this time from the recording's first message [s]
//   playback.position_s  number  read: the last message handed out [s from the first]
//   playback.duration_s  number  read: last - first message log time [s]
//   playback.seeks       number  read: seeks done
//   playback.done        bool    read: every message up to the end handed out
// No sockets, no DDS: the server hands text messages here (ws_server.hpp), the tests call it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace despin::console {

struct PlaybackState {
  bool paused = false;
  double rate = 1;
  double position_s = 0, duration_s = 0, seek_s = 0;
  std::uint64_t seeks = 0;
  bool done = false;
};

class PlaybackControl {
 public:
  virtual ~PlaybackControl() = default;
  virtual PlaybackState state() const = 0;
  virtual void set_paused(bool paused) = 0;
  virtual void set_rate(double rate) = 0;         // checked >= 0 by the caller
  virtual void seek(double offset_s) = 0;         // checked within [0, duration] by the caller
};

// One client text message: when it is a getParameters or setParameters request, applies it
// and returns what to send back (a status message per refused parameter, then the
// parameterValues message; the statuses name each refused
// one: unknown name, read-only, wrong type, out of range — nothing of a refused one is
// applied). nullopt: not a parameter request (the subscriptions' business).
std::optional<std::vector<std::string>> handle_parameter_request(std::string_view text, PlaybackControl& control);

}  // namespace despin::console

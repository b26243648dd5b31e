// `vtol-alfa replay`: publishes one real ALFA flight on the bus as the SignalFrame topic,
// the sensing path for recorded flights. The frames are exactly those `vtol-alfa eval`
// assembles (frame_assembly.hpp, the `frames:` section of the config), with header.step =
// frame index and header.stamp_ns = frame stamp; a SimStep of the same step follows each
// frame, and a SimStep with final_step = true, written again on SimEnd, ends the flight.
//
// Pacing: --speed X replays at X times the recorded rate; --fast as fast as allowed. With
// --lockstep ID1,ID2 the replay is the clock of the lockstep protocol: after frame k it
// waits for every listed component's StepAck k (re-sending frame k when the wait times out,
// as the plant does), so no reader's keep-last history can overflow and no frame is lost.
// Without --lockstep a fast replay can outrun a slow reader (SignalFrame is reliable keep-last
// 64); the detector then counts the step gaps. Before the first frame it waits for the
// SignalFrame and SimEnd readers (and the StepAck writers) to be matched.
#pragma once

#include <string>
#include <vector>

namespace vtol::alfa {

struct ReplayOptions {
  std::string data;
  std::string sequence;
  std::string config;
  double speed = 1.0;                    // x recorded rate; ignored when fast
  bool fast = false;
  std::vector<std::string> lockstep;     // components whose StepAck gates each frame
  long readers = -1;                     // SignalFrame readers to wait for; -1: lockstep count, else 1 if fast, else 0
  double discovery_timeout_s = 10.0;
  double ack_timeout_s = 0.5;            // re-send a frame when its acks take longer
  long max_resends = 20;                 // per frame, then the replay fails
  std::string source = "alfa-replay";
};

// Parses the flags after `replay` (data defaulting like eval); UsageError on bad flags.
ReplayOptions parse_replay(int argc, char** argv, const std::string& default_data);

// Returns the exit code; prints one summary line on stdout. Throws on bad config or data
// (ConfigError, InputError) and std::runtime_error when discovery or acknowledgements fail.
int run_replay(const ReplayOptions& options);

}  // namespace vtol::alfa

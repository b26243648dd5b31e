// Turns one ALFA sequence folder into the time-ordered SignalFrames a detector consumes.
//
// A frame is emitted at each message of the clock topic. Every configured signal takes the
// latest sample of its topic received at or before that time (zero-order hold, causal: no
// look-ahead), scaled to the configured unit, and is marked invalid before its topic's
// first sample or when that sample is older than `max_age_s`. Which topics and columns make
// which signal is configuration (the `frames:` section of config/detection/alfa*.yaml); this
// code knows nothing about the aircraft.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vtol/alfa/topic_csv.hpp"
#include "vtol/common/config.hpp"
#include "vtol/common/signal_frame.hpp"

namespace vtol::alfa {

struct SignalSource {
  std::string name;               // signal name in the frame
  std::string topic;              // file stem: <sequence>/<topic>.csv
  std::string commanded_column;   // empty: commanded is 0 (measured-only signal)
  std::string measured_column;
  double scale = 1.0;             // applied to both columns (unit conversion)
};

struct FrameSpec {
  std::string clock_topic;
  double max_age_s = 1.0;
  std::vector<SignalSource> signals;
};

struct TopicReport {
  std::string topic;
  long rows = 0;
  long nan_skipped = 0;
  long out_of_order = 0;
};

struct SequenceFrames {
  std::vector<SignalFrame> frames;
  std::vector<TopicReport> topics;
  long stale_samples = 0;   // signal values marked invalid for age or absence
};

// Bound matching idl/common.idl MAX_SIGNAL_PAIRS, so replay can publish the same frames.
constexpr std::size_t kMaxFrameSignals = 16;

// Reads the `frames:` section; ConfigError on missing or bad fields.
FrameSpec load_frame_spec(const ConfigNode& frames);

// Reads the topics of `sequence_dir` and assembles frames; InputError on malformed files.
SequenceFrames assemble_frames(const std::string& sequence_dir, const FrameSpec& spec);

}  // namespace vtol::alfa

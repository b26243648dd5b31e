// A bank of pair detectors fed one SignalFrame at a time: the streaming entry point that the
// detector node and the offline ALFA evaluation both call, so both raise identical alarms.
//
//   DetectorBank bank(config);               // once
//   const FrameResult& r = bank.step(frame);   // per frame: residual per pair, alarm events
//
// Per frame it looks up each referenced signal by name (a cached index makes this a string
// compare when the frame layout does not change), unwraps angle signals (the measured value
// is made continuous; the commanded value is put on the same branch, commanded = measured +
// wrap(commanded - measured)), and steps every pair. A frame whose stamp does not increase
// is rejected and counted; a pair whose signals are missing or invalid skips the frame and
// counts it. Inputs are shaped (input_shape.hpp) after the field is taken. No allocation
// after the first frame of a given layout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vtol/detection/angle.hpp"
#include "vtol/detection/pair_detector.hpp"
#include "vtol/common/signal_frame.hpp"

namespace vtol::detection {

using vtol::SignalFrame;
using vtol::SignalSample;

struct AngleSignal {
  std::string signal;
  double period = 360.0;   // 360 for degrees, 2 pi for radians
};

struct DetectorBankConfig {
  std::vector<AngleSignal> angles;
  std::vector<PairDetectorConfig> pairs;
};

// Mirrors the Alarm topic (idl/detection.idl).
struct AlarmEvent {
  std::size_t pair = 0;              // index into the bank's pairs
  std::int64_t stamp_ns = 0;         // frame at which the alarm changed
  std::int64_t onset_stamp_ns = 0;   // first sample of the run over threshold
  bool raised = false;               // true: on; false: cleared
  double statistic = 0.0;
};

struct FrameResult {
  std::int64_t stamp_ns = 0;
  bool accepted = false;                 // false: frame rejected (stamp not increasing)
  std::vector<PairResidual> residuals;   // one per pair, in config order
  std::vector<AlarmEvent> events;        // alarm changes at this frame
};

class DetectorBank {
 public:
  // Throws std::invalid_argument on duplicate pair names or invalid pair configurations.
  explicit DetectorBank(const DetectorBankConfig& config);

  const FrameResult& step(const SignalFrame& frame);

  std::size_t pair_count() const { return pairs_.size(); }
  const PairDetector& pair(std::size_t i) const { return pairs_[i]; }
  const std::string& pair_name(std::size_t i) const { return pairs_[i].config().name; }
  long frames() const { return frames_; }
  long rejected_frames() const { return rejected_frames_; }     // stamp not increasing
  long missing_samples(std::size_t i) const { return missing_[i]; }  // signal absent/invalid

 private:
  struct SignalSlot {
    std::string name;
    int angle = -1;            // index into unwrappers_, -1 for a plain signal
    std::size_t hint = 0;      // last index in the frame
    bool present = false;
    double commanded = 0.0;
    double measured = 0.0;
    double error = 0.0;
  };
  struct Binding {
    std::size_t output = 0;
    SignalField output_field = SignalField::measured;
    std::vector<std::size_t> inputs;
    std::vector<SignalField> input_fields;
    std::vector<InputTransform> shapes;   // empty: every input linear
    std::vector<double> values;   // scratch u(t)
    std::vector<std::size_t> regime;   // slots of the regime conditions' signals
  };

  std::size_t slot_for(const std::string& name);
  void resolve(const SignalFrame& frame);
  static double field_of(const SignalSlot& slot, SignalField field);

  std::vector<SignalSlot> slots_;
  std::vector<AngleUnwrapper> unwrappers_;
  std::vector<PairDetector> pairs_;
  std::vector<Binding> bindings_;
  std::vector<long> missing_;
  FrameResult result_;
  bool started_ = false;
  std::int64_t last_stamp_ns_ = 0;
  long frames_ = 0;
  long rejected_frames_ = 0;
};

}  // namespace vtol::detection

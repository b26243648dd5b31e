// Named commanded/measured pairs at one time stamp: what sensing (and ALFA replay) produce
// and the detectors consume, the core-side twin of the SignalFrame topic (idl/sensing.idl)
// without any DDS type. A signal
// that is only measured (an accelerometer axis) carries its value in `measured` and leaves
// `commanded` at 0. Units are whatever the producer speaks (deg for ALFA, rad for the
// simulation); the detector only sees numbers.
//
// To keep the per-frame path allocation-free, a producer reuses one SignalFrame object and
// overwrites its entries in place.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vtol {

struct SignalSample {
  std::string name;        // e.g. "roll", "velocity_x", "accel_x"
  double commanded = 0.0;
  double measured = 0.0;
  bool valid = true;       // false: this frame has no value for the signal
};

struct SignalFrame {
  std::int64_t stamp_ns = 0;
  std::vector<SignalSample> signals;
};

}  // namespace vtol

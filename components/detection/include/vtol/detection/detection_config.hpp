// Reads the `detector:` section of config/detection/*.yaml into the core's DetectorBankConfig.
// Times in the file are seconds and are converted to samples at the declared nominal frame
// rate (`frame_rate_hz`); ARX orders and delays are in samples. Each pair may override any
// key of `defaults`. Every error is a ConfigError naming file, line and field.
#pragma once

#include "vtol/common/config.hpp"
#include "vtol/detection/detector_bank.hpp"

namespace vtol::detection {

struct DetectorSetup {
  double frame_rate_hz = 0.0;
  DetectorBankConfig bank;
};

// `detector` is the node holding frame_rate_hz, angles, defaults and pairs.
DetectorSetup load_detector_setup(const ConfigNode& detector);

// "roll.measured", "roll.commanded", "roll.error"; a ConfigError at `where` otherwise.
SignalRef parse_signal_ref(const ConfigNode& where);

}  // namespace vtol::detection

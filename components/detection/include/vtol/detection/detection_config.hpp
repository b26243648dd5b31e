// Reads the `detector:` section of config/detection/*.yaml into the core's DetectorBankConfig.
// Times in the file are seconds and are converted to samples at the declared nominal frame
// rate (`frame_rate_hz`); ARX orders and delays are in samples. Each pair may override any
// key of `defaults`. Every error is a ConfigError naming file, line and field.
#pragma once

#include <string>
#include <vector>

#include "vtol/common/config.hpp"
#include "vtol/detection/detector_bank.hpp"

namespace vtol::detection {

struct DetectorSetup {
  double frame_rate_hz = 0.0;
  DetectorBankConfig bank;
};

// `detector` is the node holding frame_rate_hz, angles, defaults and pairs. The bank is
// built once to check it: whatever it refuses is a ConfigError at `detector` too.
DetectorSetup load_detector_setup(const ConfigNode& detector);

// "roll.measured", "roll.commanded", "roll.error"; a ConfigError at `where` otherwise.
SignalRef parse_signal_ref(const ConfigNode& where);

// The bank with only the pairs named (kept in the configuration's order), for a process that
// hosts a subset. std::invalid_argument on an unknown or repeated name, listing the known ones.
DetectorBankConfig select_pairs(const DetectorBankConfig& bank, const std::vector<std::string>& names);

}  // namespace vtol::detection

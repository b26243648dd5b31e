// How a deployment hosts a detector bank: the `processes:` block beside `detector:` in a
// detection configuration. Each entry is one vtol-detector process with its id (its
// header.source, ComponentStatus and StepAck name) and the pairs it runs; every pair of the
// bank is in exactly one entry. deploy/run.sh and the compose file start one process per
// entry, so which pairs share a process is configuration, not code. Without the block the
// whole bank is one process, "detector".
#pragma once

#include <string>
#include <vector>

#include "vtol/common/config.hpp"
#include "vtol/detection/detector_bank.hpp"

namespace vtol::detection {

struct DetectorProcess {
  std::string id;
  std::vector<std::string> pairs;
};

// `root` is the configuration file's root; a bad entry is a ConfigError naming it.
std::vector<DetectorProcess> load_detector_processes(const ConfigNode& root, const DetectorBankConfig& bank);

}  // namespace vtol::detection

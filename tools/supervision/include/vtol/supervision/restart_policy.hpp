// The restart policy of deploy/run.sh's supervisor, per component of a run: whether a
// component that dies is started again, how many times, and after what back-off. Read from
// config/deploy/supervision.yaml; every component of a run must be named (nothing is
// restarted by default or by accident).
//
// It is the policy only: the supervising (waiting for a child, logging, restarting) is
// deploy/run.sh's; what a restarted component keeps and loses is in docs/DEPLOYMENT.md.
#pragma once

#include <string>
#include <vector>

#include "vtol/common/config.hpp"

namespace vtol::supervision {

enum class Restart { kNever, kOnFailure };  // on-failure: a non-zero exit or a signal

struct RestartPolicy {
  std::string component;       // recorder, plant, scenario, sensing, controller, allocator, identifier, detector
  Restart restart = Restart::kNever;
  int max_restarts = 0;        // restarts allowed in one run
  double backoff_s = 0.0;      // wait before the first restart; doubled for each one after
};

// Every component a run starts, in this order; `detector` stands for each detector process.
const std::vector<std::string>& supervised_components();

std::vector<RestartPolicy> parse_restart_policies(const ConfigNode& root);
std::vector<RestartPolicy> load_restart_policies(const std::string& path);

// The wait before restart number `n` (1-based) under `policy`.
double backoff_before_restart_s(const RestartPolicy& policy, int n);

const char* to_string(Restart r);

constexpr const char* kDefaultSupervisionFile = "config/deploy/supervision.yaml";

}  // namespace vtol::supervision

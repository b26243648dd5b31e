// vtol-detector: hosts one pair of a detection configuration on the bus (one process per
// pair), or several.
//
//   vtol-detector --config config/detection/X.yaml [--pairs a,b] [--id NAME] [--lockstep-id NAME]
//                 [--status-period S] [--final-grace S] [--no-lockstep]
//   vtol-detector --config config/detection/X.yaml --process ID [--status-period S] [--final-grace S]
//   vtol-detector --config config/detection/X.yaml --list-processes
//
// config `detector:` -> DetectorBankConfig (the named pairs, else all) -> DetectorNode on the
// component host -> "ready" on stdout -> run until SIGTERM/SIGINT or the final step (SimEnd) -> the
// node's counters as one line on stdout. --id defaults to the lockstep id, else "detector";
// steps are acknowledged only with a lockstep id (--lockstep-id or --process).
// --process ID: one entry of the config's `processes:` block (its pairs; id and lockstep id
// ID). --list-processes: one line "ID pair,pair" per entry, for deploy/run.sh.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "detector_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/config.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/detection/detection_config.hpp"
#include "vtol/detection/detector_processes.hpp"
#include "vtol/detection/name_list.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-detector", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"config", "pairs", "process"}),
                                 vtol::bus::with_host_switch_flags({"list-processes"}));
    if (!args.positional().empty()) throw vtol::UsageError("unexpected argument '" + args.positional()[0] + "'");
    const vtol::ConfigNode root = vtol::ConfigNode::load_file(vtol::config_path(args.require("config")));
    // An ALFA evaluation file (frames, cv) is a detector file too: replay flies its bank.
    root.allow_only({"detector", "processes", "frames", "cv"});
    vtol::detection::DetectorSetup setup = vtol::detection::load_detector_setup(root["detector"]);
    const std::vector<vtol::detection::DetectorProcess> processes = vtol::detection::load_detector_processes(root, setup.bank);
    if (args.has("list-processes")) {
      for (const auto& p : processes) {
        std::string pairs;
        for (const auto& n : p.pairs) pairs += (pairs.empty() ? "" : ",") + n;
        std::printf("%s %s\n", p.id.c_str(), pairs.c_str());
      }
      return vtol::kExitOk;
    }
    std::string process_id;
    if (args.has("process")) {
      if (args.has("pairs") || args.has("id") || args.has("lockstep-id")) {
        throw vtol::UsageError("--process sets the pairs and ids: no --pairs, --id or --lockstep-id with it");
      }
      process_id = args.get("process");
      const auto it = std::find_if(processes.begin(), processes.end(), [&](const auto& p) { return p.id == process_id; });
      if (it == processes.end()) throw vtol::UsageError("--process: no process '" + process_id + "' in the config's processes");
      setup.bank = vtol::detection::select_pairs(setup.bank, it->pairs);
    }
    if (args.has("pairs")) {
      try {
        setup.bank = vtol::detection::select_pairs(setup.bank, vtol::detection::split_names(args.get("pairs")));
      } catch (const std::invalid_argument& e) {
        throw vtol::UsageError(std::string("--pairs: ") + e.what());
      }
    }
    // A process of the config is named by its id; without --lockstep-id a hand-started
    // detector acknowledges nothing (no plant waits for it).
    vtol::bus::HostOptions options = vtol::bus::host_options(args, process_id.empty() ? "detector" : process_id);
    if (!process_id.empty()) {
      options.lockstep_id = process_id;
    } else if (args.has("lockstep-id")) {
      options.id = args.get("id", options.lockstep_id);
    } else {
      options.lockstep = false;
    }
    vtol::bus::Participant participant;
    vtol::detection::DetectorNode node(participant, setup.bank, options, setup.frame_rate_hz);
    node.run();
    std::printf("%s\n", node.summary().c_str());
    return vtol::kExitOk;
  });
}

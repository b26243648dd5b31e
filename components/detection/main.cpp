// vtol-detector: hosts one pair of a detection configuration on the bus (one process per
// pair), or several.
//
//   vtol-detector --config config/detection/X.yaml [--pairs a,b] [--id NAME] [--lockstep-id NAME]
//                 [--status-period S] [--final-grace S]
//
// config `detector:` -> DetectorBankConfig (the named pairs, else all) -> DetectorNode ->
// "ready" on stdout -> run until SIGTERM/SIGINT or the final SimStep -> the node's counters
// as one line on stdout. --id defaults to the lockstep id, else "detector".
#include <cstdio>

#include "vtol/common/cli.hpp"
#include "vtol/common/config.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/detection/detection_config.hpp"
#include "vtol/detection/detector_node.hpp"
#include "vtol/detection/name_list.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-detector", [&] {
    const vtol::CommandLine args(argc, argv, {"config", "pairs", "id", "lockstep-id", "status-period", "final-grace"});
    if (!args.positional().empty()) throw vtol::UsageError("unexpected argument '" + args.positional()[0] + "'");
    const vtol::ConfigNode root = vtol::ConfigNode::load_file(vtol::config_path(args.require("config")));
    const vtol::ConfigNode detector = root["detector"];
    vtol::detection::DetectorSetup setup;
    try {
      setup = vtol::detection::load_detector_setup(detector);
      vtol::detection::DetectorBank check(setup.bank);
    } catch (const std::invalid_argument& e) {
      detector.fail(e.what());
    }
    if (args.has("pairs")) {
      try {
        setup.bank = vtol::detection::select_pairs(setup.bank, vtol::detection::split_names(args.get("pairs")));
      } catch (const std::invalid_argument& e) {
        throw vtol::UsageError(std::string("--pairs: ") + e.what());
      }
    }
    vtol::detection::DetectorNodeOptions options;
    options.lockstep_id = args.get("lockstep-id");
    options.id = args.get("id", options.lockstep_id.empty() ? "detector" : options.lockstep_id);
    options.status_period_s = args.get_double("status-period", options.status_period_s);
    options.final_grace_s = args.get_double("final-grace", options.final_grace_s);
    if (!(options.status_period_s > 0.0)) throw vtol::UsageError("--status-period must be > 0 s");
    if (!(options.final_grace_s >= 0.0)) throw vtol::UsageError("--final-grace must be >= 0 s");

    vtol::bus::Participant participant;
    vtol::detection::DetectorNode node(participant, setup.bank, options);
    std::printf("ready\n");
    std::fflush(stdout);
    node.run();
    std::printf("%s\n", node.summary().c_str());
    return vtol::kExitOk;
  });
}

// vtol-scenario: the experimenter of a run: tells the allocator the injected failure
// ("known" runs; "unaware" and "identified" runs it does not), judges the flight, writes
// summary.json.
//
//   vtol-scenario --scenario config/scenarios/X.yaml --knowledge known|unaware|identified [--summary FILE] [host flags]
//   vtol-scenario --scenario config/scenarios/X.yaml --describe    (sim_file=, duration_s=, failure=yes|no,
//                                                                   and the scenario's files: vehicle_file=, ...)
//
// Exit code: 0 when the flight passed its criteria, 1 when not, 2 on bad input.
#include <cmath>
#include <cstdio>

#include "scenario_node.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/common/shutdown.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-scenario", [&] {
    const vtol::CommandLine args(argc, argv, vtol::bus::with_host_value_flags({"scenario", "knowledge", "summary"}),
                                 vtol::bus::with_host_switch_flags({"describe"}));
    const auto setup = vtol::scenario::load_scenario_run(vtol::config_path(args.require("scenario")));
    const bool has_failure = !setup.faults.empty();
    if (args.has("describe")) {
      const vtol::scenario::ScenarioFiles& f = setup.definition.files;
      std::printf("name=%s\nsim_file=%s\nduration_s=%.6f\nfailure=%s\n", setup.definition.name.c_str(),
                  setup.definition.sim_file.c_str(), setup.definition.run_duration_s(), has_failure ? "yes" : "no");
      std::printf("vehicle_file=%s\nplant_file=%s\nsensors_file=%s\ncontroller_file=%s\nallocation_file=%s\n"
                  "identification_file=%s\ndetection_file=%s\n",
                  f.vehicle.c_str(), f.plant.c_str(), f.sensors.c_str(), f.controller.c_str(), f.allocation.c_str(),
                  f.identification.c_str(), f.detection.c_str());
      return 0;
    }
    vtol::scenario::ScenarioNodeOptions options;
    options.host = vtol::bus::host_options(args, "scenario");
    options.summary_file = args.get("summary");
    const std::string knowledge = args.get("knowledge", has_failure ? "known" : "nominal");
    if (!has_failure) {
      options.knowledge = vtol::scenario::Knowledge::kNominal;
    } else if (knowledge == "known") {
      options.knowledge = vtol::scenario::Knowledge::kKnown;
    } else if (knowledge == "unaware") {
      options.knowledge = vtol::scenario::Knowledge::kUnaware;
    } else if (knowledge == "identified") {
      options.knowledge = vtol::scenario::Knowledge::kIdentified;
    } else {
      throw vtol::UsageError("--knowledge must be known, unaware or identified, got '" + knowledge + "'");
    }
    vtol::bus::Participant participant;
    vtol::scenario::ScenarioNode node(participant, setup, options);
    return node.run();
  });
}

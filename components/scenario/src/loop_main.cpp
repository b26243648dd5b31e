// vtol-scenario-loop: flies one scenario in-process (ClosedLoop, no DDS) and writes what the
// multi-process run writes for the judge: summary.json (with the identifier's reports, as
// the scenario process records them, and the alarms of the detector bank), and with
// --trace a CSV trace.
//
//   vtol-scenario-loop SCENARIO [--knowledge known|unaware|identified] [--sensors FILE]
//                      [--detection FILE] [--identification FILE] [--out DIR] [--trace]
//
// SCENARIO is a name under config/scenarios/ or a path. --sensors replaces the scenario's
// `files.sensors`, as deploy/run.sh --sensors does for the processes; --detection the
// scenario's `files.detection`, as DETECTION_CONFIG does for the processes; --identification
// its `files.identification` (an ablation: the same flight with a source of evidence off).
// Exit code 0 exactly when passed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "vtol/common/cli.hpp"
#include "vtol/scenario/closed_loop.hpp"
#include "vtol/scenario/pipeline_record.hpp"
#include "vtol/scenario/trace_csv.hpp"

namespace {

// The identifier's complete fault set as a FaultReport entry, stamped with the time of the
// sample it was computed from (as vtol-identifier stamps its FaultReport).
vtol::scenario::ReportEntry report_of(const vtol::identification::IdentifiedFaultSet& found, double time_s) {
  vtol::scenario::ReportEntry entry;
  entry.time_s = time_s;
  entry.source = "identifier";
  for (int i = 0; i < found.count; ++i) {
    const vtol::identification::IdentifiedFault& f = found.faults[static_cast<std::size_t>(i)];
    if (f.kind != vtol::FaultKind::kNone) entry.faults.push_back({f.actuator, f.kind, f.value, f.evidence});
  }
  return entry;
}

}  // namespace

int main(int argc, char** argv) {
  return vtol::run_main("vtol-scenario-loop", [&] {
    using namespace vtol::scenario;
    const vtol::CommandLine args(argc, argv, {"knowledge", "sensors", "detection", "identification", "out"}, {"trace"});
    if (args.positional().size() != 1) {
      throw vtol::UsageError(
          "usage: vtol-scenario-loop SCENARIO [--knowledge known|unaware|identified] [--sensors FILE] [--detection FILE] "
          "[--identification FILE] [--out DIR] [--trace]");
    }
    const std::string& name = args.positional().front();
    const std::string file = std::filesystem::exists(name) ? name : scenario_file_for(name);
    const FaultKnowledge knowledge = parse_knowledge(args.get("knowledge", "known"));

    ScenarioDefinition definition = load_scenario_definition(file);
    // A flag that replaces one of the scenario's files: the file must exist.
    const auto override_file = [&](const char* flag, std::string& replaced) {
      if (!args.has(flag)) return;
      replaced = args.get(flag);
      if (!std::filesystem::is_regular_file(replaced)) throw vtol::UsageError(std::string("--") + flag + ": no file '" + replaced + "'");
    };
    override_file("sensors", definition.files.sensors);
    override_file("detection", definition.files.detection);
    override_file("identification", definition.files.identification);
    const ScenarioSetup setup = load_scenario_setup(definition);
    ClosedLoop loop(setup, {knowledge, args.has("trace"), true});
    PipelineRecord pipeline(setup.faults, setup.vehicle);
    unsigned reported_revision = 0;
    const auto start = std::chrono::steady_clock::now();
    for (bool running = true; running;) {
      const double sample_time_s = loop.time_s();
      running = loop.step();
      for (const AlarmChange& a : loop.alarm_changes()) pipeline.on_alarm(a.pair, a.raised, a.time_s);
      const vtol::identification::FaultIdentifier* id = loop.identifier();
      if (id && id->faults().revision != reported_revision) {
        reported_revision = id->faults().revision;
        pipeline.on_report(report_of(id->faults(), sample_time_s), false);
      }
    }
    const ClosedLoopResult result = loop.result();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const std::string mode = setup.faults.empty() ? "nominal" : to_string(knowledge);
    const ScenarioSummary& s = result.summary;
    if (args.has("out")) {
      const std::filesystem::path dir(args.get("out"));
      std::filesystem::create_directories(dir);
      const bool identifying = knowledge == FaultKnowledge::kIdentified;
      std::ofstream(dir / "summary.json") << to_json(s, setup.definition.name, mode, pipeline.json_fields(identifying));
      if (args.has("trace")) {
        std::ofstream csv(dir / "trace.csv");
        write_trace_csv(csv, loop.trace(), setup.vehicle);
      }
    }
    const auto opt = [](const std::optional<double>& v) { return v ? *v : -1.0; };
    std::printf("%s %s: %s crashed=%d att=%.2fdeg alt_loss=%.2fm xtrack=%.2fm final=%.2fm recovery=%.2fs "
                "(cmd %.2f, att %.2f) mission=%d/%d ctrl_complete=%d sim=%.1fs wall=%.3fs (x%.2f)\n",
                setup.definition.name.c_str(), mode.c_str(), s.passed ? "PASSED" : "FAILED", s.crashed, s.max_attitude_error_deg,
                s.altitude_loss_m, s.max_cross_track_m, s.final_position_error_m, opt(s.recovery_time_s),
                opt(s.command_settle_time_s), opt(s.attitude_settle_time_s), s.waypoints_reached, s.waypoint_count,
                result.controller.mission_complete, s.duration_s, wall_s, s.duration_s / std::max(wall_s, 1e-9));
    if (const vtol::identification::FaultIdentifier* id = loop.identifier()) {
      const vtol::identification::IdentifiedFaultSet& found = id->faults();
      for (int i = 0; i < found.count; ++i) {
        const vtol::identification::IdentifiedFault& f = found.faults[static_cast<std::size_t>(i)];
        std::printf("  identified %s %s %.4f at %.3fs (confidence %.2f, %s)\n",
                    setup.vehicle.actuators[static_cast<std::size_t>(f.actuator)].name.c_str(),
                    vtol::fault_kind_name(f.kind), f.value, f.detected_time_s, f.confidence,
                    vtol::evidence_text(f.evidence).c_str());
      }
      const vtol::identification::IdentifierDiagnostics& d = id->diagnostics();
      std::printf("  identifier: %d faults, %d residual triggers (%d started by an alarm), %d dropped (%d explained by wind, %d a second "
                  "actuator on too little evidence), %llu rejected samples\n",
                  found.count, d.triggers, d.alarm_starts, d.dropped_fits, d.wind_explained_fits, d.further_fault_drops,
                  static_cast<unsigned long long>(d.rejected_samples));
    }
    for (const CriterionVerdict& v : s.verdicts) {
      if (!v.passed) std::printf("  failed %s: %.3f (bound %.3f)\n", v.criterion, v.value, v.bound);
    }
    std::printf("  allocation outcomes: optimal %llu saturated %llu deadline %llu failed %llu\n",
                static_cast<unsigned long long>(result.allocation_outcomes[0]), static_cast<unsigned long long>(result.allocation_outcomes[1]),
                static_cast<unsigned long long>(result.allocation_outcomes[2]), static_cast<unsigned long long>(result.allocation_outcomes[3]));
    return s.passed ? 0 : 1;
  });
}

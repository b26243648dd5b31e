// vtol-alfa: tools for the ALFA real-flight failure dataset.
//
//   vtol-alfa eval [--data DIR] [--manifest FILE] --config FILE [--timeout S] [--json]
//                  [--trace DIR] [--sequence NAME]...
//   vtol-alfa replay [--data DIR] --sequence NAME --config FILE [--speed X | --fast]
//                    [--lockstep ID1,ID2] [--readers N] [--ack-timeout S] [--discovery-timeout S]
//                    [--max-resends N] [--source ID]
//
// eval: manifest -> per sequence: frames (frame_assembly) -> DetectorBank::step per frame ->
// alarms -> protocol verdict -> table or JSON.
// replay: one sequence's frames -> SignalFrame + SimStep topics (replay.hpp).
// Data folder: --data, else $VTOL_ALFA_DIR, else ../shared/alfa; manifest default
// <data>/manifest.csv. Bad flags, config or input: one line on stderr, exit 2.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "replay.hpp"
#include "vtol/alfa/evaluation.hpp"
#include "vtol/alfa/report.hpp"
#include "vtol/common/errors.hpp"
#include "vtol/common/shutdown.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtol-alfa eval [--data DIR] [--manifest FILE] --config FILE [--timeout S] [--json] [--trace DIR] "
    "[--sequence NAME]...\n"
    "       vtol-alfa replay [--data DIR] --sequence NAME --config FILE [--speed X | --fast] [--lockstep ID1,ID2] "
    "[--readers N] [--ack-timeout S] [--discovery-timeout S] [--max-resends N] [--source ID]";

std::string default_data_dir() {
  const char* env = std::getenv("VTOL_ALFA_DIR");
  return (env != nullptr && *env != '\0') ? env : "../shared/alfa";
}

struct EvalOptions {
  std::string data;
  std::string manifest;
  std::string config;
  double timeout_s = 5.0;
  bool json = false;
  std::string trace;
  std::set<std::string> sequences;
};

EvalOptions parse_eval(const std::vector<std::string>& args) {
  EvalOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw vtol::UsageError("flag " + a + " needs a value");
      return args[++i];
    };
    if (a == "--data") {
      o.data = value();
    } else if (a == "--manifest") {
      o.manifest = value();
    } else if (a == "--config") {
      o.config = value();
    } else if (a == "--timeout") {
      const std::string& v = value();
      try {
        std::size_t used = 0;
        o.timeout_s = std::stod(v, &used);
        if (used != v.size() || !(o.timeout_s >= 0.0)) throw std::invalid_argument(v);
      } catch (const std::exception&) {
        throw vtol::UsageError("--timeout: expected seconds >= 0, got '" + v + "'");
      }
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--trace") {
      o.trace = value();
    } else if (a == "--sequence") {
      o.sequences.insert(value());
    } else {
      throw vtol::UsageError("unknown flag '" + a + "'");
    }
  }
  if (o.config.empty()) throw vtol::UsageError("--config FILE is required");
  if (o.data.empty()) o.data = default_data_dir();
  if (o.manifest.empty()) o.manifest = o.data + "/manifest.csv";
  return o;
}

int run_eval(const EvalOptions& o) {
  const vtol::alfa::EvalConfig config = vtol::alfa::load_eval_config(o.config);
  if (!std::filesystem::is_directory(o.data)) throw vtol::InputError(o.data, 0, "ALFA data folder not found");
  std::vector<vtol::alfa::ManifestEntry> manifest = vtol::alfa::read_manifest(o.manifest);
  if (!o.sequences.empty()) {
    std::vector<vtol::alfa::ManifestEntry> chosen;
    for (const auto& e : manifest) {
      if (o.sequences.count(e.sequence)) chosen.push_back(e);
    }
    if (chosen.size() != o.sequences.size()) throw vtol::UsageError("--sequence: a name is not in " + o.manifest);
    manifest = chosen;
  }
  if (!o.trace.empty()) std::filesystem::create_directories(o.trace);
  const vtol::alfa::EvaluationReport report = vtol::alfa::evaluate(o.data, manifest, config, o.timeout_s, o.trace);
  if (o.json) {
    vtol::alfa::print_json(std::cout, report);
  } else {
    vtol::alfa::print_table(std::cout, report);
  }
  return vtol::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::cerr << kUsage << "\n";
      return args.empty() ? vtol::kExitBadInput : vtol::kExitOk;
    }
    if (args[0] == "replay") return vtol::alfa::run_replay(vtol::alfa::parse_replay(argc - 1, argv + 1, default_data_dir()));
    if (args[0] != "eval") throw vtol::UsageError("unknown subcommand '" + args[0] + "' (expected eval or replay)");
    return run_eval(parse_eval({args.begin() + 1, args.end()}));
  } catch (const vtol::UsageError& e) {
    std::cerr << "vtol-alfa: " << e.what() << " (vtol-alfa --help for usage)\n";
    return vtol::kExitBadInput;
  } catch (const vtol::ConfigError& e) {
    std::cerr << "vtol-alfa: config error: " << e.what() << "\n";
    return vtol::kExitBadInput;
  } catch (const vtol::InputError& e) {
    std::cerr << "vtol-alfa: input error: " << e.what() << "\n";
    return vtol::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "vtol-alfa: " << e.what() << "\n";
    return vtol::kExitFailure;
  }
}

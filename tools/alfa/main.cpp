// vtol-alfa: tools for the ALFA real-flight failure dataset.
//
//   vtol-alfa eval [--data DIR[,DIR...]] [--manifest FILE] --config FILE [--timeout S] [--json]
//                  [--trace DIR] [--sequence NAME]...
//   vtol-alfa cv [--data DIR[,DIR...]] --config FILE [--folds flight|day] [--timeout S] [--json]
//   vtol-alfa replay [--data DIR] --sequence NAME --config FILE [--speed X | --fast]
//                    [--lockstep ID1,ID2] [--readers N] [--ack-timeout S] [--discovery-timeout S]
//                    [--max-resends N] [--source ID]
//
// eval: manifest -> per sequence: frames (frame_assembly) -> DetectorBank::step per frame ->
// alarms -> protocol verdict -> table or JSON, per folder and pooled.
// cv: cross-validation of the config's declared free parameters (cross_validation.hpp).
// replay: one sequence's frames -> SignalFrame + SimStep topics, the last also on SimEnd (replay.hpp).
// Data folders: --data (comma-separated), else $VTOL_ALFA_DIR, else ../shared/alfa; each
// folder's manifest is <dir>/manifest.csv (--manifest overrides it for a single folder).
// Bad flags, config or input: one line on stderr, exit 2.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "replay.hpp"
#include "vtol/alfa/cross_validation.hpp"
#include "vtol/alfa/evaluation.hpp"
#include "vtol/alfa/report.hpp"
#include "vtol/common/errors.hpp"
#include "vtol/common/shutdown.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vtol-alfa eval [--data DIR[,DIR...]] [--manifest FILE] --config FILE [--timeout S] [--json] [--trace DIR] "
    "[--sequence NAME]...\n"
    "       vtol-alfa cv [--data DIR[,DIR...]] --config FILE [--folds flight|day] [--timeout S] [--json]\n"
    "       vtol-alfa replay [--data DIR] --sequence NAME --config FILE [--speed X | --fast] [--lockstep ID1,ID2] "
    "[--readers N] [--ack-timeout S] [--discovery-timeout S] [--max-resends N] [--source ID]";

std::string default_data_dir() {
  const char* env = std::getenv("VTOL_ALFA_DIR");
  return (env != nullptr && *env != '\0') ? env : "../shared/alfa";
}

struct EvalOptions {
  std::vector<std::string> data;
  std::string manifest;
  std::string config;
  double timeout_s = 5.0;
  bool json = false;
  std::string trace;
  std::set<std::string> sequences;
  std::string folds;   // cv only; empty: the config's cv.folds
};

std::vector<std::string> split_list(const std::string& flag, const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    items.push_back(text.substr(start, comma - start));
    if (items.back().empty()) throw vtol::UsageError(flag + ": empty entry in '" + text + "'");
    start = comma + 1;
  }
  return items;
}

// Flags shared by eval and cv; `cv` selects which of the others are accepted.
EvalOptions parse_eval(const std::vector<std::string>& args, bool cv) {
  EvalOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw vtol::UsageError("flag " + a + " needs a value");
      return args[++i];
    };
    if (a == "--data") {
      o.data = split_list(a, value());
    } else if (a == "--folds" && cv) {
      o.folds = value();
      if (o.folds != "flight" && o.folds != "day") throw vtol::UsageError("--folds: expected flight or day, got '" + o.folds + "'");
    } else if (a == "--manifest" && !cv) {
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
    } else if (a == "--trace" && !cv) {
      o.trace = value();
    } else if (a == "--sequence" && !cv) {
      o.sequences.insert(value());
    } else {
      throw vtol::UsageError("unknown flag '" + a + "'");
    }
  }
  if (o.config.empty()) throw vtol::UsageError("--config FILE is required");
  if (o.data.empty()) o.data = {default_data_dir()};
  if (!o.manifest.empty() && o.data.size() > 1) throw vtol::UsageError("--manifest needs a single --data folder");
  return o;
}

// The folders' manifests, restricted to the --sequence names when given.
std::vector<vtol::alfa::DataSet> load_data(const EvalOptions& o) {
  std::vector<vtol::alfa::DataSet> data;
  std::size_t chosen = 0;
  for (const std::string& dir : o.data) {
    if (!std::filesystem::is_directory(dir)) throw vtol::InputError(dir, 0, "ALFA data folder not found");
    vtol::alfa::DataSet set{dir, vtol::alfa::read_manifest(o.manifest.empty() ? dir + "/manifest.csv" : o.manifest)};
    if (!o.sequences.empty()) {
      const auto unwanted = [&](const vtol::alfa::ManifestEntry& e) { return o.sequences.count(e.sequence) == 0; };
      set.manifest.erase(std::remove_if(set.manifest.begin(), set.manifest.end(), unwanted), set.manifest.end());
    }
    chosen += set.manifest.size();
    data.push_back(std::move(set));
  }
  if (!o.sequences.empty() && chosen != o.sequences.size()) {
    throw vtol::UsageError("--sequence: a name is not in the manifests of the --data folders");
  }
  return data;
}

int run_eval(const EvalOptions& o) {
  const vtol::alfa::EvalConfig config = vtol::alfa::load_eval_config(o.config);
  const std::vector<vtol::alfa::DataSet> data = load_data(o);
  if (!o.trace.empty()) std::filesystem::create_directories(o.trace);
  const vtol::alfa::EvaluationReport report = vtol::alfa::evaluate(data, config, o.timeout_s, o.trace);
  if (o.json) {
    vtol::alfa::print_json(std::cout, report);
  } else {
    vtol::alfa::print_table(std::cout, report);
  }
  return vtol::kExitOk;
}

int run_cv(const EvalOptions& o) {
  std::optional<vtol::alfa::FoldKind> folds;
  if (o.folds == "flight") folds = vtol::alfa::FoldKind::flight;
  if (o.folds == "day") folds = vtol::alfa::FoldKind::day;
  const vtol::alfa::CvReport report = vtol::alfa::cross_validate(load_data(o), o.config, folds, o.timeout_s);
  if (o.json) {
    vtol::alfa::print_cv_json(std::cout, report);
  } else {
    vtol::alfa::print_cv_table(std::cout, report);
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
    if (args[0] == "cv") return run_cv(parse_eval({args.begin() + 1, args.end()}, true));
    if (args[0] != "eval") throw vtol::UsageError("unknown subcommand '" + args[0] + "' (expected eval, cv or replay)");
    return run_eval(parse_eval({args.begin() + 1, args.end()}, false));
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

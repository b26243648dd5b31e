// vtol-supervision: prints the restart policy of deploy/run.sh's supervisor, one component
// a line, for the script to read (it parses no YAML itself):
//
//   vtol-supervision --config config/deploy/supervision.yaml
//   -> COMPONENT RESTART MAX_RESTARTS BACKOFF_S   (e.g. "allocator on-failure 3 0.000")
//
// Exit code 0, or 2 on a bad file (naming file, line and field).
#include <cstdio>

#include "vtol/common/cli.hpp"
#include "vtol/common/paths.hpp"
#include "vtol/supervision/restart_policy.hpp"

int main(int argc, char** argv) {
  return vtol::run_main("vtol-supervision", [&] {
    const vtol::CommandLine args(argc, argv, {"config"});
    if (!args.positional().empty()) throw vtol::UsageError("unexpected argument '" + args.positional()[0] + "'");
    const std::string file = vtol::config_path(args.get("config", vtol::supervision::kDefaultSupervisionFile));
    for (const auto& p : vtol::supervision::load_restart_policies(file)) {
      std::printf("%s %s %d %.3f\n", p.component.c_str(), to_string(p.restart), p.max_restarts, p.backoff_s);
    }
    return 0;
  });
}

// vtol-partition: prints a partition map (deploy/hil/*.yaml) for deploy/run.sh and
// deploy/hil/make_cyclone_config.sh to read (they parse no YAML themselves):
//
//   vtol-partition --config deploy/hil/two_hosts.yaml
//   -> host NAME ADDRESS           one line per host, in the file's order
//   -> component NAME HOST         one line per component
//
// Exit code 0, or 2 on a bad file (naming file, line and field).
#include <cstdio>

#include "vtol/common/cli.hpp"
#include "vtol/supervision/partition.hpp"

int main(int argc, char** argv) {
  return vtol::run_main("vtol-partition", [&] {
    const vtol::CommandLine args(argc, argv, {"config"});
    if (!args.positional().empty()) throw vtol::UsageError("unexpected argument '" + args.positional()[0] + "'");
    const auto hosts = vtol::supervision::load_partition(args.require("config"));
    for (const auto& h : hosts) std::printf("host %s %s\n", h.name.c_str(), h.address.c_str());
    for (const auto& h : hosts) {
      for (const auto& c : h.components) std::printf("component %s %s\n", c.c_str(), h.name.c_str());
    }
    return 0;
  });
}

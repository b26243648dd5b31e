// vtol-topic: inspect the stack's topics from any host on the domain, like `ros2 topic`.
//
//   vtol-topic list [--wait S]                      discovered topics, types, endpoints
//   vtol-topic echo TOPIC [--count N] [--timeout S] samples as `field: value unit`
//   vtol-topic hz TOPIC [--window S] [--duration S] sample rate
//   vtol-topic record --out DIR (TOPIC... | --all) [--duration S] [--until-final-step] [--pass-ms MS]
//
// Common: --domain N (else $VTOL_DOMAIN_ID, else 0), --qos FILE (else config/qos.yaml).
#include <cstdio>

#include "commands.hpp"
#include "vtol/common/shutdown.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("vtol-topic", [&] {
    const vtol::CommandLine args(argc, argv, {"domain", "qos", "wait", "count", "timeout", "window", "duration", "out", "drain", "pass-ms"},
                                 {"all", "until-final-step", "help"});
    if (args.has("help") || args.positional().empty()) {
      std::printf("usage: vtol-topic list|echo TOPIC|hz TOPIC|record --out DIR (TOPIC...|--all) [options]\n");
      return args.has("help") ? 0 : vtol::kExitBadInput;
    }
    vtol::bus::BusOptions options;
    options.domain_id = static_cast<int>(args.get_int("domain", -1));
    options.qos_file = args.get("qos");
    vtol::bus::Participant participant(options);
    const std::string& command = args.positional()[0];
    if (command == "list") return vtol::topic_tool::list_topics(participant, args);
    if (command == "echo") return vtol::topic_tool::echo_topic(participant, args);
    if (command == "hz") return vtol::topic_tool::topic_rate(participant, args);
    if (command == "record") return vtol::topic_tool::record_topics(participant, args);
    throw vtol::UsageError("unknown command '" + command + "' (list, echo, hz, record)");
  });
}

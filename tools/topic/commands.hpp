// The subcommands of vtol-topic. Each returns the process exit code.
#pragma once

#include "vtol/common/cli.hpp"
#include "vtol/common/participant.hpp"

namespace vtol::topic_tool {

int list_topics(bus::Participant& p, const CommandLine& args);
int echo_topic(bus::Participant& p, const CommandLine& args);
int topic_rate(bus::Participant& p, const CommandLine& args);
int record_topics(bus::Participant& p, const CommandLine& args);

}  // namespace vtol::topic_tool

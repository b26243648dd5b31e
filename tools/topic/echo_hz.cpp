// `vtol-topic echo TOPIC` prints each sample as `field: value unit` lines;
// `vtol-topic hz TOPIC` prints the sample rate once per window.
#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "untyped_reader.hpp"
#include "vtol/common/sample_format.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/common/waitset.hpp"

namespace vtol::topic_tool {

namespace {
using Clock = std::chrono::steady_clock;

std::string one_topic(const CommandLine& args, const char* command) {
  if (args.positional().size() != 2) throw UsageError(std::string(command) + " needs exactly one TOPIC");
  return args.positional()[1];
}
}  // namespace

const reflect::TypeInfo& type_of_topic(const bus::Participant& p, const std::string& topic) {
  const bus::TopicEntry& entry = p.qos().topic(topic);
  const reflect::TypeInfo* type = reflect::find_type(entry.type);
  if (!type) throw ConfigError(p.qos().source(), 0, "topics." + topic + ".type", "no IDL type '" + entry.type + "'");
  return *type;
}

int echo_topic(bus::Participant& p, const CommandLine& args) {
  const std::string topic = one_topic(args, "echo");
  const long max_count = args.get_int("count", 0);        // 0: until interrupted
  const double timeout_s = args.get_double("timeout", 0);  // 0: no timeout
  UntypedReader reader(p, topic, type_of_topic(p, topic));
  bus::WaitSet ws(p);
  ws.attach(reader);
  long printed = 0;
  const auto start = Clock::now();
  while (!ShutdownSignal::requested()) {
    ws.wait(0.2);
    reader.take_each([&](const void* sample) {
      if (max_count > 0 && printed >= max_count) return;
      std::printf("%s---\n", bus::readable(reader.type(), sample).c_str());
      ++printed;
    });
    std::fflush(stdout);
    if (max_count > 0 && printed >= max_count) return 0;
    if (timeout_s > 0 && std::chrono::duration<double>(Clock::now() - start).count() > timeout_s) {
      std::fprintf(stderr, "vtol-topic: no more samples on %s within %.1f s (%ld printed)\n", topic.c_str(), timeout_s, printed);
      return printed > 0 && max_count == 0 ? 0 : 1;
    }
  }
  return 0;
}

int topic_rate(bus::Participant& p, const CommandLine& args) {
  const std::string topic = one_topic(args, "hz");
  const double window_s = args.get_double("window", 1.0);
  const double duration_s = args.get_double("duration", 0);
  UntypedReader reader(p, topic, type_of_topic(p, topic));
  bus::WaitSet ws(p);
  ws.attach(reader);
  const auto start = Clock::now();
  auto window_start = start;
  long in_window = 0;
  while (!ShutdownSignal::requested()) {
    ws.wait(0.05);
    in_window += reader.take_each([](const void*) {});
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - window_start).count();
    if (elapsed >= window_s) {
      std::printf("%s: %.2f Hz (%ld samples in %.2f s)\n", topic.c_str(), in_window / elapsed, in_window, elapsed);
      std::fflush(stdout);
      in_window = 0;
      window_start = now;
    }
    if (duration_s > 0 && std::chrono::duration<double>(now - start).count() >= duration_s) break;
  }
  return 0;
}

}  // namespace vtol::topic_tool

// vtol-rogue: a participant the stack did not start, publishing what would hurt it most:
// ActuatorCommands (the plant's input) and FaultReports naming a healthy motor lost (the
// allocator's). The DDS Security tests run it beside a flight, secured and not.
//
//   vtol-rogue [--source NAME] [--rate HZ] [--duration S]
//
// Joins the domain as CYCLONEDDS_URI says (an identity of its own, or none). A writer that
// DDS Security refuses locally is reported at the end (`TOPIC: refused: reason`); the rest
// goes on.
// Commands are one value long (the plant rejects and logs them, naming the source) and
// stamped with a step no flight reaches, so a lockstep plant that hears them counts them
// without applying them. Ends with `TOPIC: written N, matched readers at most M` per writer
// (SIGTERM or --duration).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include "vtol/common/cli.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/shutdown.hpp"

using namespace vtol;
using Clock = std::chrono::steady_clock;

namespace {

template <typename T>
struct RogueWriter {
  const std::string topic;
  std::unique_ptr<bus::Writer<T>> writer;
  std::string refused;  // why DDS Security did not let us create the writer
  long written = 0;
  uint32_t matched_max = 0;

  RogueWriter(bus::Participant& p, std::string topic_name) : topic(std::move(topic_name)) {
    try {
      writer = std::make_unique<bus::Writer<T>>(p, topic);
    } catch (const bus::DdsError& e) {
      refused = e.what();
    }
  }
  void write(const T& sample) {
    if (!writer) return;
    writer->write(sample);
    ++written;
    matched_max = std::max(matched_max, writer->matched_readers());
  }
  void report() const {
    if (!writer) {
      std::printf("%s: refused: %s\n", topic.c_str(), refused.c_str());
    } else {
      std::printf("%s: written %ld, matched readers at most %u\n", topic.c_str(), written, matched_max);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  ShutdownSignal::install();
  return run_main("vtol-rogue", [&] {
    const CommandLine args(argc, argv, {"source", "rate", "duration"}, {});
    const std::string source = args.get("source", "rogue");
    const double rate_hz = args.get_double("rate", 5.0);
    const double duration_s = args.get_double("duration", 0.0);  // 0: until SIGTERM
    if (!(rate_hz > 0.0)) throw UsageError("--rate must be > 0 Hz");
    bus::Participant p;
    RogueWriter<vtol_msg_ActuatorCommand> commands(p, "ActuatorCommand");
    RogueWriter<vtol_msg_FaultReport> reports(p, "FaultReport");
    std::printf("ready\n");
    std::fflush(stdout);

    vtol_msg_ActuatorCommand cmd{};
    cmd.header.step = std::numeric_limits<uint64_t>::max();
    std::snprintf(cmd.header.source, sizeof cmd.header.source, "%s", source.c_str());
    cmd.count = 1;
    cmd.command[0] = 100.0;
    vtol_msg_FaultReport report{};
    std::snprintf(report.header.source, sizeof report.header.source, "%s", source.c_str());
    report.count = 1;
    report.faults[0].actuator = 0;  // rotor_front_right, healthy
    report.faults[0].kind = vtol_msg_FAULT_LOSS;
    report.faults[0].value = 0.0;

    const auto start = Clock::now();
    while (!ShutdownSignal::requested() &&
           (duration_s <= 0.0 || std::chrono::duration<double>(Clock::now() - start).count() < duration_s)) {
      commands.write(cmd);
      ++report.report_id;  // header.step 0: due at the allocator's next step
      reports.write(report);
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate_hz));
    }
    commands.report();
    reports.report();
    return 0;
  });
}

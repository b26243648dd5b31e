// `vtol-topic record --out DIR [TOPIC... | --all]`: one CSV per topic, a header of field
// names with units, one row per sample in arrival order. Stops on SIGINT/SIGTERM, after
// --duration, or (with --until-final-step) once the plant announces the final lockstep
// step and the remaining samples have drained. Files are flushed after every pass, so a
// killed recorder loses at most the samples in flight and those of one pass.
//
// A pass takes what every topic holds, at most one pass every --pass-ms (default 5 ms): the
// readers keep all history, so nothing is lost between passes, and the recorder is not woken
// for each of the ~20 samples of every lockstep step (it was, on the same 2 cores as the
// loop it records: docs/BENCHMARKS.md, "Cutting the handshake").
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "untyped_reader.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/sample_format.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/common/waitset.hpp"

namespace vtol::topic_tool {

namespace {
using Clock = std::chrono::steady_clock;

struct Recording {
  std::unique_ptr<UntypedReader> reader;
  std::ofstream csv;
  long rows = 0;
};
}  // namespace

int record_topics(bus::Participant& p, const CommandLine& args) {
  const std::string out_dir = args.require("out");
  const double duration_s = args.get_double("duration", 0);
  const double drain_s = args.get_double("drain", 0.5);
  const bool until_final = args.has("until-final-step");
  const double pass_s = args.get_double("pass-ms", 5.0) * 1e-3;
  if (!(pass_s >= 0.0 && pass_s <= 1.0)) throw UsageError("--pass-ms must be in [0, 1000]");
  std::vector<std::string> topics(args.positional().begin() + 1, args.positional().end());
  if (args.has("all")) {
    if (!topics.empty()) throw UsageError("record takes TOPIC names or --all, not both");
    for (const auto& [name, entry] : p.qos().topics()) topics.push_back(name);
  }
  if (topics.empty()) throw UsageError("record needs TOPIC names or --all");
  std::filesystem::create_directories(out_dir);

  Log log("recorder");
  bus::WaitSet ws(p);
  std::vector<Recording> recordings;
  recordings.reserve(topics.size());
  for (const auto& topic : topics) {
    Recording r;
    r.reader = std::make_unique<UntypedReader>(p, topic, type_of_topic(p, topic));
    const std::string path = out_dir + "/" + topic + ".csv";
    r.csv.open(path);
    if (!r.csv) throw std::runtime_error("cannot write " + path);
    r.csv << bus::csv_header(r.reader->type()) << '\n';
    ws.attach(*r.reader);
    recordings.push_back(std::move(r));
  }
  log.info("recording " + std::to_string(topics.size()) + " topics to " + out_dir);

  const auto start = Clock::now();
  Clock::time_point final_seen{};
  bool final_step = false;
  Clock::time_point pass_began{};
  while (!ShutdownSignal::requested()) {
    const auto next_pass = pass_began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(pass_s));
    if (Clock::now() < next_pass) std::this_thread::sleep_until(next_pass);
    ws.wait(0.1);
    pass_began = Clock::now();
    for (auto& r : recordings) {
      const bool is_step = r.reader->topic_name() == "SimStep";
      const int n = r.reader->take_each([&](const void* sample) {
        r.csv << bus::csv_row(r.reader->type(), sample) << '\n';
        ++r.rows;
        if (is_step && static_cast<const vtol_msg_SimStep*>(sample)->final_step && !final_step) {
          final_step = true;
          final_seen = Clock::now();
        }
      });
      if (n > 0) r.csv.flush();
    }
    const auto now = Clock::now();
    if (duration_s > 0 && std::chrono::duration<double>(now - start).count() >= duration_s) break;
    if (until_final && final_step && std::chrono::duration<double>(now - final_seen).count() >= drain_s) break;
  }
  for (auto& r : recordings) {
    log.info(r.reader->topic_name() + ": " + std::to_string(r.rows) + " samples");
  }
  return 0;
}

}  // namespace vtol::topic_tool

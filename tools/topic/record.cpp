// `vtol-topic record --out DIR [TOPIC... | --all]`: one CSV per topic, a header of field
// names with units, one row per sample in arrival order. Stops on SIGINT/SIGTERM, after
// --duration, or (with --until-final-step) once the plant announces the final lockstep
// step and the remaining samples have drained. Files are flushed as samples arrive, so a
// killed recorder loses at most the samples in flight.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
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
  while (!ShutdownSignal::requested()) {
    ws.wait(0.1);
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

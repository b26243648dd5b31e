// ALFA flight -> SignalFrame / SimStep on the bus, paced, or in lockstep with the detectors.
#include "replay.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "vtol/alfa/frame_assembly.hpp"
#include "vtol/common/cli.hpp"
#include "vtol/common/config.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/detection/name_list.hpp"
#include "vtol/common/signal_frame_message.hpp"

namespace vtol::alfa {

using Clock = std::chrono::steady_clock;

ReplayOptions parse_replay(int argc, char** argv, const std::string& default_data) {
  const CommandLine args(argc, argv,
                         {"data", "sequence", "config", "speed", "lockstep", "readers", "discovery-timeout", "ack-timeout",
                          "max-resends", "source"},
                         {"fast"});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  ReplayOptions o;
  o.data = args.get("data", default_data);
  o.sequence = args.require("sequence");
  o.config = args.require("config");
  o.fast = args.has("fast");
  if (o.fast && args.has("speed")) throw UsageError("--speed and --fast exclude each other");
  o.speed = args.get_double("speed", o.speed);
  if (!(o.speed > 0.0)) throw UsageError("--speed must be > 0");
  if (args.has("lockstep")) {
    try {
      o.lockstep = detection::split_names(args.get("lockstep"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--lockstep: ") + e.what());
    }
  }
  o.readers = args.get_int("readers", o.readers);
  if (o.readers < -1) throw UsageError("--readers must be >= 0");
  o.discovery_timeout_s = args.get_double("discovery-timeout", o.discovery_timeout_s);
  o.ack_timeout_s = args.get_double("ack-timeout", o.ack_timeout_s);
  o.max_resends = args.get_int("max-resends", o.max_resends);
  if (!(o.discovery_timeout_s > 0.0) || !(o.ack_timeout_s > 0.0) || o.max_resends < 0) {
    throw UsageError("--discovery-timeout and --ack-timeout must be > 0, --max-resends >= 0");
  }
  o.source = args.get("source", o.source);
  return o;
}

namespace {

// Blocks until `writer` has `count` matched readers or the timeout passes.
template <typename W>
bool wait_matched(const W& writer, long count, Clock::time_point deadline) {
  while (static_cast<long>(writer.matched_readers()) < count) {
    if (Clock::now() >= deadline || ShutdownSignal::requested()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

double interval_s(const std::vector<SignalFrame>& frames, std::size_t k) {
  if (frames.size() < 2) return 0.0;
  const std::size_t a = k == 0 ? 0 : k - 1;
  return 1e-9 * static_cast<double>(frames[a + 1].stamp_ns - frames[a].stamp_ns);
}

}  // namespace

int run_replay(const ReplayOptions& o) {
  const Log log("alfa-replay");
  const FrameSpec spec = load_frame_spec(ConfigNode::load_file(o.config)["frames"]);
  const SequenceFrames flight = assemble_frames(o.data + "/" + o.sequence, spec);
  const std::vector<SignalFrame>& frames = flight.frames;

  bus::Participant participant;
  bus::Writer<vtol_msg_SignalFrame> frame_writer(participant, "SignalFrame");
  bus::Writer<vtol_msg_SimStep> step_writer(participant, "SimStep");
  bus::Writer<vtol_msg_SimStep> end_writer(participant, "SimEnd");  // the final step, what the detectors end on
  std::unique_ptr<bus::LockstepBarrier> barrier;
  if (!o.lockstep.empty()) barrier = std::make_unique<bus::LockstepBarrier>(participant, o.lockstep);

  const long readers = o.readers >= 0 ? o.readers : !o.lockstep.empty() ? static_cast<long>(o.lockstep.size()) : o.fast ? 1 : 0;
  const auto discovery_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.discovery_timeout_s));
  if (barrier && !barrier->wait_discovered(o.discovery_timeout_s)) {
    throw std::runtime_error("lockstep components not discovered within " + std::to_string(o.discovery_timeout_s) + " s");
  }
  if (!wait_matched(frame_writer, readers, discovery_deadline) || !wait_matched(end_writer, readers, discovery_deadline)) {
    throw std::runtime_error("fewer than " + std::to_string(readers) + " SignalFrame/SimEnd readers matched within " +
                             std::to_string(o.discovery_timeout_s) + " s");
  }

  vtol_msg_SignalFrame message;
  vtol_msg_SimStep step{};
  bus::stamp(step, 0, 0, o.source);
  long resends = 0;
  const auto start = Clock::now();
  const std::int64_t first_stamp_ns = frames.front().stamp_ns;
  std::size_t sent = 0;
  for (std::size_t k = 0; k < frames.size() && !ShutdownSignal::requested(); ++k) {
    if (!o.fast) {
      const double due_s = 1e-9 * static_cast<double>(frames[k].stamp_ns - first_stamp_ns) / o.speed;
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(due_s)));
    }
    vtol::to_message(frames[k], k, o.source, message);
    step.header.step = k;
    step.header.stamp_ns = frames[k].stamp_ns;
    step.dt_s = interval_s(frames, k);
    step.final_step = false;
    for (long attempt = 0;; ++attempt) {
      frame_writer.write(message);
      step_writer.write(step);
      if (!barrier) break;
      const std::vector<std::string> missing = barrier->wait_all(k, o.ack_timeout_s);
      if (missing.empty()) break;
      if (ShutdownSignal::requested()) break;
      if (attempt >= o.max_resends) {
        std::string names;
        for (const std::string& m : missing) names += (names.empty() ? "" : ", ") + m;
        throw std::runtime_error("no StepAck " + std::to_string(k) + " from " + names + " after " +
                                 std::to_string(attempt + 1) + " sends");
      }
      ++resends;
    }
    sent = k + 1;
  }
  step.final_step = true;
  step.header.step = sent == 0 ? 0 : sent - 1;
  step_writer.write(step);
  end_writer.write(step);
  // Reliable delivery of the last samples before the writers go away with the process,
  // bounded by the time one frame may take to be acknowledged with all its re-sends.
  const auto delivery_ns = static_cast<dds_duration_t>(1e9 * o.ack_timeout_s * static_cast<double>(o.max_resends + 1));
  dds_wait_for_acks(frame_writer.handle(), delivery_ns);
  dds_wait_for_acks(step_writer.handle(), delivery_ns);
  dds_wait_for_acks(end_writer.handle(), delivery_ns);
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("replayed %zu of %zu frames of %s in %.2f s (resends %ld)\n", sent, frames.size(), o.sequence.c_str(),
              wall_s, resends);
  std::fflush(stdout);
  if (sent < frames.size()) log.warn("stopped by signal before the last frame");
  return sent == frames.size() ? kExitOk : kExitFailure;
}

}  // namespace vtol::alfa

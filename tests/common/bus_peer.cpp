// vtol-bus-peer: a small real DDS process for the common layer's multi-process tests.
//
//   vtol-bus-peer publish TOPIC --count N [--rate HZ] [--wait-readers K] [--hold]
//   vtol-bus-peer subscribe TOPIC --count N [--timeout S]
//   vtol-bus-peer member --id NAME --expect K [--timeout S]
//   vtol-bus-peer pong
//
// publish writes samples whose header.step counts 0..N-1 (ActuatorCommand, FaultReport,
// VehicleState); subscribe prints `step K` per sample; member announces itself on
// ComponentStatus and reports when it has seen K distinct members (itself included);
// pong answers every SimStep with a StepAck of the same step (round-trip benchmark).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <thread>

#include "vtol/common/cli.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/common/waitset.hpp"

using namespace vtol;
using Clock = std::chrono::steady_clock;

namespace {

template <typename T>
void fill(T& s, uint64_t step) {
  std::memset(&s, 0, sizeof s);
  s.header.step = step;
  s.header.stamp_ns = static_cast<int64_t>(step) * 1000000;
  std::snprintf(s.header.source, sizeof s.header.source, "bus-peer");
}

template <typename T>
int publish(bus::Participant& p, const std::string& topic, const CommandLine& args) {
  bus::Writer<T> writer(p, topic);
  const long count = args.get_int("count", 10);
  const double rate = args.get_double("rate", 100.0);
  const long wait_readers = args.get_int("wait-readers", 0);
  const auto wait_until = Clock::now() + std::chrono::seconds(20);
  while (static_cast<long>(writer.matched_readers()) < wait_readers && Clock::now() < wait_until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (static_cast<long>(writer.matched_readers()) < wait_readers) {
    std::printf("no readers\n");
    return 1;
  }
  std::printf("matched %u\n", writer.matched_readers());
  std::fflush(stdout);
  // The writer sees a reader before that reader has matched the writer, and a volatile
  // reader drops what arrives in between (a recorder under load once missed step 0): give
  // the other side of the match a moment.
  if (wait_readers > 0) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  for (long i = 0; (count == 0 || i < count) && !ShutdownSignal::requested(); ++i) {
    T s;
    fill(s, static_cast<uint64_t>(i));
    writer.write(s);
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate));
  }
  std::printf("published %ld\n", count);
  std::fflush(stdout);
  while (args.has("hold") && !ShutdownSignal::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return 0;
}

template <typename T>
int subscribe(bus::Participant& p, const std::string& topic, const CommandLine& args) {
  bus::Reader<T> reader(p, topic);
  bus::WaitSet ws(p);
  ws.attach(reader);
  std::printf("ready\n");
  std::fflush(stdout);
  const long count = args.get_int("count", 10);
  const auto deadline = Clock::now() + std::chrono::duration<double>(args.get_double("timeout", 10.0));
  // Done when the last sample (step count-1) arrived: a keep-last reader may legitimately
  // skip intermediate samples when it is slower than the writer, never the last one.
  long received = 0;
  bool last_seen = false;
  while (!last_seen && Clock::now() < deadline && !ShutdownSignal::requested()) {
    ws.wait(0.1);
    received += reader.take_each([&](const T& s) {
      std::printf("step %llu\n", static_cast<unsigned long long>(s.header.step));
      last_seen = last_seen || static_cast<long>(s.header.step) >= count - 1;
    });
    std::fflush(stdout);
  }
  std::printf("done %ld\n", received);
  return last_seen ? 0 : 1;
}

int member(bus::Participant& p, const CommandLine& args) {
  const std::string id = args.require("id");
  const long expect = args.get_int("expect", 2);
  bus::Writer<vtol_msg_ComponentStatus> writer(p, "ComponentStatus");
  bus::Reader<vtol_msg_ComponentStatus> reader(p, "ComponentStatus");
  vtol_msg_ComponentStatus s;
  fill(s, 0);
  std::snprintf(s.component, sizeof s.component, "%s", id.c_str());
  s.state = vtol_msg_COMPONENT_RUNNING;
  writer.write(s);
  std::set<std::string> seen;
  const auto deadline = Clock::now() + std::chrono::duration<double>(args.get_double("timeout", 30.0));
  while (static_cast<long>(seen.size()) < expect && Clock::now() < deadline && !ShutdownSignal::requested()) {
    reader.take_each([&](const vtol_msg_ComponentStatus& m) { seen.insert(m.component); });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("saw %zu\n", seen.size());
  std::fflush(stdout);
  while (!ShutdownSignal::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return static_cast<long>(seen.size()) >= expect ? 0 : 1;
}

struct PongContext {
  bus::Writer<vtol_msg_StepAck>* ack;
  vtol_msg_StepAck reply;
};

void on_ping(dds_entity_t reader, void* arg) {
  auto* ctx = static_cast<PongContext*>(arg);
  void* samples[16] = {nullptr};
  dds_sample_info_t infos[16];
  const int n = dds_take(reader, samples, infos, 16, 16);
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    ctx->reply.header.step = static_cast<const vtol_msg_SimStep*>(samples[i])->header.step;
    ctx->ack->write(ctx->reply);
  }
  if (n > 0) dds_return_loan(reader, samples, n);
}

int pong(bus::Participant& p, bool listener) {
  bus::Reader<vtol_msg_SimStep> ping(p, "SimStep");
  bus::Writer<vtol_msg_StepAck> ack(p, "StepAck");
  if (listener) {
    PongContext ctx{&ack, {}};
    fill(ctx.reply, 0);
    dds_listener_t* l = dds_create_listener(&ctx);
    dds_lset_data_available(l, on_ping);
    dds_set_listener(ping.handle(), l);
    std::printf("ready\n");
    std::fflush(stdout);
    while (!ShutdownSignal::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    dds_set_listener(ping.handle(), nullptr);
    dds_delete_listener(l);
    return 0;
  }
  bus::WaitSet ws(p);
  ws.attach(ping);
  std::printf("ready\n");
  std::fflush(stdout);
  vtol_msg_StepAck reply;
  fill(reply, 0);
  std::snprintf(reply.component, sizeof reply.component, "pong");
  while (!ShutdownSignal::requested()) {
    ws.wait(0.2);
    ping.take_each([&](const vtol_msg_SimStep& s) {
      reply.header.step = s.header.step;
      ack.write(reply);
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ShutdownSignal::install();
  return run_main("vtol-bus-peer", [&] {
    const CommandLine args(argc, argv, {"count", "rate", "wait-readers", "timeout", "id", "expect"}, {"hold", "listener"});
    if (args.positional().empty()) throw UsageError("publish|subscribe|member");
    bus::Participant p;
    const std::string& mode = args.positional()[0];
    if (mode == "member") return member(p, args);
    if (mode == "pong") return pong(p, args.has("listener"));
    if (args.positional().size() != 2) throw UsageError(mode + " needs a TOPIC");
    const std::string& topic = args.positional()[1];
    const bool pub = mode == "publish";
    if (topic == "ActuatorCommand") return pub ? publish<vtol_msg_ActuatorCommand>(p, topic, args) : subscribe<vtol_msg_ActuatorCommand>(p, topic, args);
    if (topic == "FaultReport") return pub ? publish<vtol_msg_FaultReport>(p, topic, args) : subscribe<vtol_msg_FaultReport>(p, topic, args);
    if (topic == "VehicleState") return pub ? publish<vtol_msg_VehicleState>(p, topic, args) : subscribe<vtol_msg_VehicleState>(p, topic, args);
    throw UsageError("unsupported topic " + topic);
  });
}

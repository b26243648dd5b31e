// DDS layer cost, each figure beside its baseline in the same run:
//  - in-process write + take of an ActuatorCommand through our Writer/Reader vs the raw
//    Cyclone C API with the same QoS;
//  - cross-process round trip (SimStep -> StepAck through a `vtol-bus-peer pong` process)
//    through our layer; tools/bench.d/loop.sh runs `ddsperf ping/pong` beside it.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "vtol/common/endpoint.hpp"
#include "vtol/common/waitset.hpp"

namespace {

vtol::bus::Participant& participant() {
  static vtol::bus::Participant p;
  return p;
}

void BM_WriteTake_Ours(benchmark::State& state) {
  auto& p = participant();
  vtol::bus::Writer<vtol_msg_ActuatorCommand> w(p, "ActuatorCommand");
  vtol::bus::Reader<vtol_msg_ActuatorCommand> r(p, "ActuatorCommand");
  vtol_msg_ActuatorCommand cmd{};
  cmd.count = 12;
  double sink = 0;
  for (auto _ : state) {
    ++cmd.header.step;
    w.write(cmd);
    r.take_each([&](const vtol_msg_ActuatorCommand& c) { sink += c.command[0]; });
  }
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_WriteTake_Ours);

void BM_WriteTake_RawC(benchmark::State& state) {
  auto& p = participant();
  const auto& profile = p.qos().profile(p.qos().topic("ActuatorCommand").profile);
  const auto qos = vtol::bus::make_qos(profile);
  const dds_entity_t topic = dds_create_topic(p.handle(), &vtol_msg_ActuatorCommand_desc, "ActuatorCommandRaw", qos.get(), nullptr);
  const dds_entity_t w = dds_create_writer(p.handle(), topic, qos.get(), nullptr);
  const dds_entity_t r = dds_create_reader(p.handle(), topic, qos.get(), nullptr);
  vtol_msg_ActuatorCommand cmd{};
  cmd.count = 12;
  double sink = 0;
  for (auto _ : state) {
    ++cmd.header.step;
    dds_write(w, &cmd);
    void* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    const int n = dds_take(r, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) sink += static_cast<const vtol_msg_ActuatorCommand*>(samples[i])->command[0];
    }
    if (n > 0) dds_return_loan(r, samples, n);
  }
  benchmark::DoNotOptimize(sink);
  dds_delete(r);
  dds_delete(w);
  dds_delete(topic);
}
BENCHMARK(BM_WriteTake_RawC);

// Round trip to another process. Percentiles are reported as counters (us).
void BM_RoundTrip_Ours(benchmark::State& state) {
  auto& p = participant();
  // Arg 0: the peer answers from a waitset loop (our default); 1: from a DDS listener.
  const bool listener = state.range(0) == 1;
  const pid_t child = fork();
  if (child == 0) {
    freopen("/dev/null", "w", stdout);
    const std::string peer = std::string(VTOL_BIN_DIR) + "/vtol-bus-peer";
    if (listener) {
      execl(peer.c_str(), peer.c_str(), "pong", "--listener", static_cast<char*>(nullptr));
    } else {
      execl(peer.c_str(), peer.c_str(), "pong", static_cast<char*>(nullptr));
    }
    _exit(127);
  }
  {
    vtol::bus::Writer<vtol_msg_SimStep> ping(p, "SimStep");
    vtol::bus::Reader<vtol_msg_StepAck> ack(p, "StepAck");
    vtol::bus::WaitSet ws(p);
    ws.attach(ack);
    // Wait for discovery both ways before timing.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while ((ping.matched_readers() == 0 || ack.status().matched_writers == 0) && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    vtol_msg_SimStep s{};
    // One round trip: write, wait for the matching ack. A sample written before the peer's
    // reader has discovered our writer is not delivered (volatile), so resend on silence.
    auto round_trip = [&] {
      ++s.header.step;
      ping.write(s);
      bool answered = false;
      while (!answered) {
        if (!ws.wait(0.2)) ping.write(s);
        ack.take_each([&](const vtol_msg_StepAck& a) { answered = answered || a.header.step == s.header.step; });
      }
    };
    for (int i = 0; i < 100; ++i) round_trip();  // warm-up: discovery complete both ways
    std::vector<double> rtt_us;
    rtt_us.reserve(100000);
    for (auto _ : state) {
      const auto t0 = std::chrono::steady_clock::now();
      round_trip();
      rtt_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(rtt_us.begin(), rtt_us.end());
    if (!rtt_us.empty()) {
      state.counters["p50_us"] = rtt_us[rtt_us.size() / 2];
      state.counters["p99_us"] = rtt_us[std::min(rtt_us.size() - 1, rtt_us.size() * 99 / 100)];
    }
  }
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
}
BENCHMARK(BM_RoundTrip_Ours)->Arg(0)->Arg(1)->MinTime(2.0)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

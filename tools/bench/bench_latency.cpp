// Sensor-to-actuator latency of a running stack: for every step k, the time from this
// process receiving SensorData k to receiving ActuatorCommand k (sensing -> controller ->
// allocator, two hops and two computations). Run beside a realtime scenario on the same
// DDS domain; prints p50 and p99 in microseconds and the number of steps measured.
//
//   bench_latency [--duration S] [--skip S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "vtol/common/cli.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/common/waitset.hpp"

int main(int argc, char** argv) {
  vtol::ShutdownSignal::install();
  return vtol::run_main("bench_latency", [&] {
    const vtol::CommandLine args(argc, argv, {"duration", "skip"});
    const double duration_s = args.get_double("duration", 10.0);
    const double skip_s = args.get_double("skip", 2.0);  // start-up transients
    vtol::bus::Participant p;
    vtol::bus::Reader<vtol_msg_SensorData> sensors(p, "SensorData");
    vtol::bus::Reader<vtol_msg_ActuatorCommand> commands(p, "ActuatorCommand");
    vtol::bus::WaitSet ws(p);
    ws.attach(sensors);
    ws.attach(commands);
    using Clock = std::chrono::steady_clock;
    std::unordered_map<uint64_t, Clock::time_point> sensed;
    std::vector<double> latency_us;
    const auto start = Clock::now();
    while (!vtol::ShutdownSignal::requested() && std::chrono::duration<double>(Clock::now() - start).count() < duration_s) {
      ws.wait(0.1);
      const auto now = Clock::now();
      sensors.take_each([&](const vtol_msg_SensorData& s) { sensed.emplace(s.header.step, now); });
      commands.take_each([&](const vtol_msg_ActuatorCommand& c) {
        const auto it = sensed.find(c.header.step);
        if (it == sensed.end()) return;
        if (std::chrono::duration<double>(now - start).count() > skip_s) {
          latency_us.push_back(std::chrono::duration<double, std::micro>(now - it->second).count());
        }
        sensed.erase(sensed.begin(), sensed.end());
      });
    }
    if (latency_us.empty()) {
      std::fprintf(stderr, "bench_latency: no step seen with both SensorData and ActuatorCommand\n");
      return 1;
    }
    std::sort(latency_us.begin(), latency_us.end());
    std::printf("p50_us %.1f\np99_us %.1f\nsteps %zu\n", latency_us[latency_us.size() / 2],
                latency_us[std::min(latency_us.size() - 1, latency_us.size() * 99 / 100)], latency_us.size());
    return 0;
  });
}

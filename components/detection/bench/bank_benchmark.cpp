// Cost of one frame through a whole configured bank (the figure a detector node pays per
// SignalFrame): config/detection/alfa.yaml and tiltrotor.yaml from the repository, and any
// file named in $VTOL_BENCH_DETECTION_CONFIG (to compare with an earlier configuration).
// Frames carry every signal the pairs read, as smooth random walks, so every RLS, monitor
// and effectiveness sum does its usual work. items_per_second = frames per second on one core.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "vtol/detection/detection_config.hpp"

namespace {

using vtol::detection::DetectorBankConfig;
using vtol::SignalFrame;

constexpr int kFrames = 4096;   // pre-generated, cycled

std::vector<SignalFrame> frames_for(const DetectorBankConfig& bank) {
  std::set<std::string> names;
  for (const auto& p : bank.pairs) {
    names.insert(p.output.signal);
    for (const auto& in : p.inputs) names.insert(in.signal);
    for (const auto& r : p.regime) names.insert(r.signal.signal);
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<SignalFrame> frames(kFrames);
  std::vector<double> commanded(names.size(), 0.0), measured(names.size(), 0.0);
  for (int t = 0; t < kFrames; ++t) {
    std::size_t k = 0;
    for (const std::string& name : names) {
      commanded[k] = 0.98 * commanded[k] + n(rng);
      measured[k] = 0.8 * measured[k] + 0.2 * commanded[k] + 0.1 * n(rng);
      frames[static_cast<std::size_t>(t)].signals.push_back({name, commanded[k], measured[k], true});
      ++k;
    }
  }
  return frames;
}

void BM_BankFrame(benchmark::State& state, const std::string& path) {
  const vtol::ConfigNode root = vtol::ConfigNode::load_file(path);
  const DetectorBankConfig config = vtol::detection::load_detector_setup(root["detector"]).bank;
  std::vector<SignalFrame> frames = frames_for(config);
  vtol::detection::DetectorBank bank(config);
  std::size_t i = 0;
  std::int64_t stamp = 0;
  for (auto _ : state) {
    SignalFrame& f = frames[i];
    f.stamp_ns = (stamp += 50'000'000);
    benchmark::DoNotOptimize(bank.step(f).residuals.data());
    i = (i + 1) % frames.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["pairs"] = static_cast<double>(config.pairs.size());
}

const bool registered = [] {
  const std::string source = VTOL_SOURCE_DIR;
  benchmark::RegisterBenchmark("BM_BankFrame/alfa", BM_BankFrame, source + "/config/detection/alfa.yaml");
  benchmark::RegisterBenchmark("BM_BankFrame/tiltrotor", BM_BankFrame, source + "/config/detection/tiltrotor.yaml");
  if (const char* extra = std::getenv("VTOL_BENCH_DETECTION_CONFIG"); extra != nullptr && *extra != '\0') {
    benchmark::RegisterBenchmark("BM_BankFrame/extra", BM_BankFrame, std::string(extra));
  }
  return true;
}();

}  // namespace

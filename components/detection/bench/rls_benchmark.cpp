// Cost of one pair update: recursive least squares (na = nb = 5, bias: 11 parameters), a
// full PairDetector step (ARX + Z-score) and an effectiveness channel step (the roll
// effectiveness of config/detection/alfa.yaml), beside the naive alternative measured in the
// same run: a batch least-squares refit over the last 200 samples at every sample.
// items_per_second = pair-updates per second on one core.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <random>
#include <vector>

#include "vtol/detection/pair_detector.hpp"
#include "vtol/detection/recursive_least_squares.hpp"

namespace {

using vtol::detection::RegressorVector;

constexpr int kParameters = 11;     // na = 5, nb = 5, bias
constexpr int kSamples = 4096;      // pre-generated data, cycled
constexpr int kBatchWindow = 200;   // samples in the naive refit (10 s at 20 Hz)

struct Data {
  std::vector<RegressorVector> phi;
  std::vector<double> y;
  std::vector<double> u;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    std::mt19937 rng(42);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> ys(kSamples + 8, 0.0), us(kSamples + 8, 0.0);
    for (int t = 5; t < kSamples + 5; ++t) {
      us[t] = n(rng);
      ys[t] = 0.5 * ys[t - 1] - 0.1 * ys[t - 2] + 0.8 * us[t] + 0.2 * us[t - 1] + 0.01 * n(rng);
      RegressorVector phi(kParameters);
      for (int i = 0; i < 5; ++i) phi(i) = ys[t - 1 - i];
      for (int j = 0; j < 5; ++j) phi(5 + j) = us[t - j];
      phi(10) = 1.0;
      out.phi.push_back(phi);
      out.y.push_back(ys[t]);
      out.u.push_back(us[t]);
    }
    return out;
  }();
  return d;
}

void BM_RlsUpdate(benchmark::State& state) {
  const Data& d = data();
  vtol::detection::RecursiveLeastSquares rls(kParameters, {0.995, 1e3, 1e6});
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rls.update(d.phi[i], d.y[i]));
    i = (i + 1) % d.phi.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RlsUpdate);

// Steps one pair over the cycled data, one sample per iteration.
void step_pair(benchmark::State& state, const vtol::detection::PairDetectorConfig& c) {
  const Data& d = data();
  vtol::detection::PairDetector pair(c);
  std::size_t i = 0;
  std::int64_t stamp = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pair.step(stamp++, d.y[i], &d.u[i]));
    i = (i + 1) % d.y.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PairDetectorStep(benchmark::State& state) {
  vtol::detection::PairDetectorConfig c;
  c.name = "bench";
  c.inputs = {{"u", vtol::detection::SignalField::commanded}};
  c.arx.na = 5;
  c.arx.inputs = {{5, 0}};
  c.arx.bias = true;
  c.rls = {0.995, 1e3, 1e6};
  c.monitor.window_samples = 20;
  c.monitor.scale_samples = 1200;
  c.monitor.clip_sigma = 3.0;
  step_pair(state, c);
}
BENCHMARK(BM_PairDetectorStep);

void BM_EffectivenessStep(benchmark::State& state) {
  vtol::detection::PairDetectorConfig c;
  c.name = "bench";
  c.model = vtol::detection::ChannelModel::effectiveness;
  c.inputs = {{"u", vtol::detection::SignalField::error}};
  c.effectiveness = {4, 0.5, 40, 1200, 0.7};
  c.monitor.threshold = 0.5;
  c.monitor.persistence_samples = 20;
  step_pair(state, c);
}
BENCHMARK(BM_EffectivenessStep);

// Naive baseline: at every sample, rebuild the normal equations over the last window and
// solve them (what RLS replaces).
void BM_BatchRefitPerSample(benchmark::State& state) {
  const Data& d = data();
  using Matrix = Eigen::Matrix<double, kParameters, kParameters>;
  using Vector = Eigen::Matrix<double, kParameters, 1>;
  std::size_t i = kBatchWindow;
  for (auto _ : state) {
    Matrix a = Matrix::Identity() * 1e-6;
    Vector b = Vector::Zero();
    for (std::size_t k = i - kBatchWindow; k < i; ++k) {
      const Vector phi = d.phi[k];
      a.noalias() += phi * phi.transpose();
      b.noalias() += phi * d.y[k];
    }
    const Vector theta = a.ldlt().solve(b);
    benchmark::DoNotOptimize(theta.data());
    i = i + 1 < d.phi.size() ? i + 1 : kBatchWindow;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BatchRefitPerSample);

}  // namespace

BENCHMARK_MAIN();

// Cost of one FaultIdentifier step (items_per_second = control steps per second on one
// core): hover (feedback path only; the residual path sleeps below its airspeed), cruise
// (feedback, wrench residual, trigger) and cruise while a trigger's hypotheses are being
// fitted (effectiveness matrix per step). Baseline in the same run: one evaluation of the
// effectiveness model's wrench and matrix, the flight code's per-step model cost that the
// allocator pays too.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "vtol/identification/fault_identifier.hpp"

namespace {

using namespace vtol;
using identification::ActuatorVector;

constexpr double kDtS = 0.004;
constexpr int kSamples = 4096;  // pre-generated, cycled

const vehicle::VehicleDescription& tiltrotor() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return v;
}
const identification::IdentificationConfig& config() {
  static const identification::IdentificationConfig c =
      identification::load_identification_config(identification::kDefaultIdentificationFile);
  return c;
}

ActuatorVector trim(bool cruise) {
  ActuatorVector u = ActuatorVector::Zero();
  for (int r = 0; r < 4; ++r) {
    u[r] = cruise ? 2.25 : tiltrotor().weight_n() / 4.0;
    u[4 + r] = cruise ? 1.5 : 0.0;
  }
  return u;
}

std::vector<sensing::SensorSample> samples(bool cruise) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<sensing::SensorSample> out(kSamples);
  const ActuatorVector u = trim(cruise);
  for (int k = 0; k < kSamples; ++k) {
    sensing::SensorSample& s = out[static_cast<std::size_t>(k)];
    s.time_s = (k + 1) * kDtS;
    s.accel_body_mps2 = Eigen::Vector3d(0.05 * n(rng), 0.05 * n(rng), -9.8 + 0.05 * n(rng));
    s.gyro_body_radps = Eigen::Vector3d(0.003 * n(rng), 0.003 * n(rng), 0.003 * n(rng));
    s.airspeed_valid = true;
    s.airspeed_mps = cruise ? 18.0 + 0.3 * n(rng) : 0.0;
    s.gnss_valid = true;
    s.velocity_ned_mps = Eigen::Vector3d(cruise ? 18.0 : 0.0, 0.0, 0.0);
    s.actuator_count = 12;
    for (int i = 0; i < 8; ++i) {
      s.actuator_feedback_valid[static_cast<std::size_t>(i)] = true;
      s.actuator_feedback[i] = u[i];
    }
  }
  return out;
}

void run_steps(benchmark::State& state, bool cruise, double trigger_threshold) {
  identification::IdentificationConfig c = config();
  c.residual.trigger_threshold = trigger_threshold;  // 0: a trigger at every re-arm
  c.residual.rearm_hold_s = 0.0;
  c.residual.fit_window_s = c.residual.max_fit_window_s = 1e9;  // keep fitting once triggered
  identification::FaultIdentifier id(tiltrotor(), c, kDtS);
  const ActuatorVector u = trim(cruise);
  id.reset(u);
  const std::vector<sensing::SensorSample> data = samples(cruise);
  const double q_pa = vehicle::EffectivenessModel(tiltrotor()).dynamic_pressure_pa(cruise ? 18.0 : 0.0);
  std::size_t k = 0;
  for (auto _ : state) {
    identification::IdentifierInput in{&data[k], u, q_pa};
    benchmark::DoNotOptimize(id.update(in));
    k = (k + 1) % data.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_IdentifierStep_Hover(benchmark::State& state) { run_steps(state, false, config().residual.trigger_threshold); }
void BM_IdentifierStep_Cruise(benchmark::State& state) { run_steps(state, true, 1e9); }
void BM_IdentifierStep_CruiseFitting(benchmark::State& state) { run_steps(state, true, 0.0); }

void BM_EffectivenessWrenchAndMatrix(benchmark::State& state) {
  const vehicle::EffectivenessModel model(tiltrotor());
  ActuatorVector u = trim(true);
  const double q_pa = model.dynamic_pressure_pa(18.0);
  for (auto _ : state) {
    u[8] += 1e-9;
    benchmark::DoNotOptimize(model.wrench(u, q_pa));
    benchmark::DoNotOptimize(model.matrix(u, q_pa));
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_IdentifierStep_Hover)->MinTime(0.5);
BENCHMARK(BM_IdentifierStep_Cruise)->MinTime(0.5);
BENCHMARK(BM_IdentifierStep_CruiseFitting)->MinTime(0.5);
BENCHMARK(BM_EffectivenessWrenchAndMatrix)->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();

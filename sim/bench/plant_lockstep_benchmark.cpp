// Closed-loop plant over DDS in lockstep: vtol-plant as a real process, this benchmark as
// its only lockstep component (a trivial commander answering every step with the hover
// trim), one iteration = one control period (VehicleState, ActuatorState, SimStep out;
// ActuatorCommand and StepAck back; 4 physics steps). Beside it, the same control period
// of the plant core in this process: the difference is the price of the process boundary.
// Counters: steps_per_second (control steps) and real_time_factor (simulated s per wall s).
#include <benchmark/benchmark.h>
#include <signal.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "vtol/common/participant.hpp"
#include "vtol/sim/testing/lockstep_commander.hpp"
#include "vtol/sim/tiltrotor_plant.hpp"
#include "vtol/testing/child_process.hpp"

namespace {

using namespace vtol;

std::string source_path(const std::string& relative) { return std::string(VTOL_SOURCE_DIR) + "/" + relative; }

constexpr int kControlSteps = 5000;  // 20 s of simulated time at 250 Hz

void set_rates(benchmark::State& state, double control_period_s) {
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * control_period_s, benchmark::Counter::kIsRate);
}

// Baseline: the same control period in this process, command applied each period.
void BM_PlantControlPeriodInProcess(benchmark::State& state) {
  const auto vehicle = vehicle::load_vehicle(source_path(vehicle::kDefaultVehicleFile));
  const auto config = sim::load_plant_config(source_path(sim::kDefaultPlantFile), vehicle);
  const auto scenario = sim::load_scenario(source_path("config/sim/hover.yaml"), vehicle);
  sim::TiltrotorPlant plant(vehicle, config, scenario);
  const sim::ActuatorCommand command = plant.command();
  for (auto _ : state) {
    plant.apply_command(command);
    plant.step_control_period();
    benchmark::DoNotOptimize(plant.vehicle_state().position_ned_m);
  }
  set_rates(state, plant.control_period_s());
}
BENCHMARK(BM_PlantControlPeriodInProcess)->Iterations(kControlSteps)->UseRealTime();

void BM_PlantControlPeriodOverDdsLockstep(benchmark::State& state) {
  vtol::testing::isolate_dds_domain();
  const auto vehicle = vehicle::load_vehicle(source_path(vehicle::kDefaultVehicleFile));
  const auto config = sim::load_plant_config(source_path(sim::kDefaultPlantFile), vehicle);
  const auto scenario = sim::load_scenario(source_path("config/sim/hover.yaml"), vehicle);
  const sim::TiltrotorPlant reference(vehicle, config, scenario);
  const std::vector<double> trim(reference.command().value.data(), reference.command().value.data() + reference.command().count);

  bus::Participant participant;
  sim::testing::LockstepCommander commander(participant, "commander", false);
  // Long enough never to end inside the measurement; stopped with SIGTERM after it.
  vtol::testing::ChildProcess plant({vtol::testing::bin_path("vtol-plant"), "--scenario", source_path("config/sim/hover.yaml"),
                                     "--lockstep", "commander", "--duration", "100000"});
  if (!plant.wait_for_line("ready", std::chrono::seconds(15)) || !commander.wait_for_plant(15.0)) {
    state.SkipWithError("vtol-plant did not start");
    return;
  }
  // Warm-up outside the measurement: discovery settles, step 0 may be repeated.
  for (int i = 0; i < 100; ++i) {
    const auto s = commander.next_step(10.0);
    if (!s) {
      state.SkipWithError("vtol-plant went silent during warm-up");
      return;
    }
    commander.command_and_ack(s->step, trim);
  }
  for (auto _ : state) {
    const auto s = commander.next_step(10.0);
    if (!s) {
      state.SkipWithError("vtol-plant went silent");
      break;
    }
    commander.command_and_ack(s->step, trim);
  }
  plant.signal(SIGTERM);
  plant.wait(std::chrono::seconds(10));
  set_rates(state, reference.control_period_s());
}
BENCHMARK(BM_PlantControlPeriodOverDdsLockstep)->Iterations(kControlSteps)->UseRealTime();

}  // namespace

// Cost of one flight-controller step per phase (hover, forward transition, cruise), beside
// the bare attitude/rate loop as the baseline measured in the same run. At 250 Hz the step
// has 4 ms; in lockstep its cost adds directly to the closed-loop real-time factor.
#include <benchmark/benchmark.h>

#include <string>

#include "vtol/control/attitude_controller.hpp"
#include "vtol/control/controller_config.hpp"
#include "vtol/control/flight_controller.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/control/rotation.hpp"

namespace {

using namespace vtol;
using namespace vtol::control;

const vehicle::VehicleDescription& bench_vehicle() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(std::string(VTOL_SOURCE_DIR) + "/" + vehicle::kDefaultVehicleFile);
  return v;
}

ControllerConfig bench_config() {
  return load_controller_config(std::string(VTOL_SOURCE_DIR) + "/" + kDefaultControllerFile, bench_vehicle());
}

Mission bench_mission(const char* waypoints) {
  return parse_mission(ConfigNode::parse(std::string("acceptance_radius_m: 1\ncruise_acceptance_radius_m: 20\nwaypoints:\n") + waypoints));
}

SensorEstimate level_sample(double speed_mps, double altitude_m) {
  SensorEstimate s;
  s.accel_body_mps2 = Eigen::Vector3d(0.0, 0.0, -bench_vehicle().gravity_mps2);
  s.gyro_body_radps = Eigen::Vector3d(0.01, -0.02, 0.005);
  s.attitude_q_wxyz = wxyz_from_quaternion(quaternion_from_euler_rpy(Eigen::Vector3d(0.02, 0.01, 0.0)));
  s.euler_rpy_rad = Eigen::Vector3d(0.02, 0.01, 0.0);
  s.airspeed_valid = true;
  s.airspeed_mps = speed_mps;
  s.gnss_valid = true;
  s.position_ned_m = Eigen::Vector3d(0.3, -0.2, -altitude_m);
  s.velocity_ned_mps = Eigen::Vector3d(speed_mps, 0.1, 0.05);
  return s;
}

void run_steps(benchmark::State& state, const char* waypoints, double speed_mps, FlightPhase expected) {
  FlightController controller(bench_config(), bench_vehicle(), bench_mission(waypoints));
  const SensorEstimate sample = level_sample(speed_mps, 20.0);
  controller.step(sample);
  controller.step(sample);
  if (controller.status().phase != expected) {
    state.SkipWithError("controller not in the phase this benchmark measures");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(controller.step(sample));
}

void BM_AttitudeRateLoop(benchmark::State& state) {
  const ControllerConfig config = bench_config();
  AttitudeController controller(bench_vehicle().inertia_kgm2);
  const Eigen::Quaterniond q = quaternion_from_euler_rpy(Eigen::Vector3d(0.02, 0.01, 0.0));
  const Eigen::Quaterniond q_sp = quaternion_from_euler_rpy(Eigen::Vector3d(0.1, -0.05, 0.2));
  const Eigen::Vector3d rate(0.01, -0.02, 0.005);
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.update(config.attitude_multirotor, q, rate, q_sp, Eigen::Vector3d::Zero(), config.dt_s));
  }
}
BENCHMARK(BM_AttitudeRateLoop);

void BM_StepHover(benchmark::State& state) {
  run_steps(state, "  - {action: hover, position_ned_m: [0, 0, -20], hold_s: 3600}\n", 0.0, FlightPhase::kMultirotor);
}
BENCHMARK(BM_StepHover);

void BM_StepTransition(benchmark::State& state) {
  run_steps(state,
            "  - {action: transition, position_ned_m: [1.0e6, 0, -20]}\n"
            "  - {action: cruise, position_ned_m: [2.0e6, 0, -20]}\n",
            0.0, FlightPhase::kTransitionToFixedWing);
}
BENCHMARK(BM_StepTransition);

void BM_StepCruise(benchmark::State& state) {
  run_steps(state, "  - {action: cruise, position_ned_m: [1.0e6, 0, -20]}\n", 18.0, FlightPhase::kFixedWing);
}
BENCHMARK(BM_StepCruise);

}  // namespace

BENCHMARK_MAIN();

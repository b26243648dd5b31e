// Plant step cost and real-time factor at the configured physics rate, with aerodynamics,
// rotor and servo models and collision checking, beside a bare DART free body stepped in
// the same run (the floor DART itself sets). Wall-clock times; counter `real_time_factor`:
// simulated seconds per wall-clock second. Run by tools/bench.d/sim.sh.
#include <benchmark/benchmark.h>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>
#include <string>

#include "vtol/sim/aerodynamics.hpp"
#include "vtol/sim/tiltrotor_plant.hpp"

namespace {

using namespace vtol;

std::string source_path(const std::string& relative) { return std::string(VTOL_SOURCE_DIR) + "/" + relative; }

void set_real_time_factor(benchmark::State& state, double dt_s) {
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * dt_s, benchmark::Counter::kIsRate);
}

// Baseline: one free body with the vehicle's mass, no shapes, no forces but gravity.
void BM_BareDartFreeBody(benchmark::State& state) {
  const auto vehicle = vehicle::load_vehicle(source_path(vehicle::kDefaultVehicleFile));
  const auto config = sim::load_plant_config(source_path(sim::kDefaultPlantFile), vehicle);
  auto world = dart::simulation::World::create();
  world->setTimeStep(config.physics_dt_s());
  world->setGravity(Eigen::Vector3d(0.0, 0.0, vehicle.gravity_mps2));
  auto skeleton = dart::dynamics::Skeleton::create("free_body");
  auto* body = skeleton->createJointAndBodyNodePair<dart::dynamics::FreeJoint>().second;
  body->setMass(vehicle.mass_kg);
  world->addSkeleton(skeleton);
  for (auto _ : state) {
    body->addExtForce(Eigen::Vector3d(0.0, 0.0, -vehicle.weight_n()));
    world->step();
    benchmark::DoNotOptimize(body->getLinearVelocity());
  }
  set_real_time_factor(state, config.physics_dt_s());
}
BENCHMARK(BM_BareDartFreeBody)->Iterations(200000)->UseRealTime();

// The aerodynamic model alone at cruise (all plates and surfaces in attached flow).
void BM_AerodynamicWrench(benchmark::State& state) {
  const auto vehicle = vehicle::load_vehicle(source_path(vehicle::kDefaultVehicleFile));
  const sim::AerodynamicModel aero(vehicle);
  Eigen::Vector3d air_velocity(18.0, 0.1, 0.2);
  const Eigen::Vector3d rate(0.01, 0.02, 0.03);
  sim::SurfaceDeflections deflection = sim::SurfaceDeflections::Constant(0.02);
  for (auto _ : state) {
    benchmark::DoNotOptimize(air_velocity);
    benchmark::DoNotOptimize(aero.wrench(air_velocity, rate, deflection));
  }
}
BENCHMARK(BM_AerodynamicWrench)->UseRealTime();

// One physics step of the full plant in a scenario, commands held at the scenario's trim.
void run_plant(benchmark::State& state, const char* scenario_file) {
  const auto vehicle = vehicle::load_vehicle(source_path(vehicle::kDefaultVehicleFile));
  const auto config = sim::load_plant_config(source_path(sim::kDefaultPlantFile), vehicle);
  const auto scenario = sim::load_scenario(source_path(scenario_file), vehicle);
  sim::TiltrotorPlant plant(vehicle, config, scenario);
  const sim::ActuatorCommand command = plant.command();
  const int substeps = config.substeps_per_control_period();
  int k = 0;
  for (auto _ : state) {
    if (k++ % substeps == 0) plant.apply_command(command);
    plant.step_physics();
    benchmark::DoNotOptimize(plant.vehicle_state().position_ned_m);
  }
  set_real_time_factor(state, config.physics_dt_s());
}

void BM_PlantStepHover(benchmark::State& state) { run_plant(state, "config/sim/hover.yaml"); }
void BM_PlantStepCruise(benchmark::State& state) { run_plant(state, "config/sim/cruise.yaml"); }
// Resting on the gear: four active contacts every step, the most expensive case.
void BM_PlantStepOnGround(benchmark::State& state) { run_plant(state, "config/sim/ground_idle.yaml"); }
// 20 s of simulated time each: long enough for a stable figure, short enough that the
// open-loop vehicle stays in its trim.
constexpr int kSteps = 20000;
BENCHMARK(BM_PlantStepHover)->Iterations(kSteps)->UseRealTime();
BENCHMARK(BM_PlantStepCruise)->Iterations(kSteps)->UseRealTime();
BENCHMARK(BM_PlantStepOnGround)->Iterations(kSteps)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

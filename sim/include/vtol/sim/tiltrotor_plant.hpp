// The tiltrotor plant: DART rigid-body dynamics of the airframe and its tilting arms
// (revolute joints driven by the tilt servos), ground contact on the gear with collision
// shapes, and every step the forces of the rotors (motor dynamics, thrust along each arm,
// H-force, drag torque by spin direction), the airframe aerodynamics, the wind, and any
// injected actuator failure. The truth it produces is the world the flight code flies in.
//
// Per control period a node calls, in this order:
//   apply_command(cmd)     12 actuator values in physical units; NaN/Inf rejected, out of
//                          range clamped, both counted, never integrated
//   inject(fault)          optional; takes effect at fault.at_time_s
//   step_control_period()  physics_rate / control_rate physics steps (e.g. 4 x 1 ms)
//   vehicle_state(), actuator_state()
// Deterministic: the same vehicle, plant config, scenario and command sequence give
// bit-identical states. No clocks, no files, no DDS; DART stays behind this header.
#pragma once

#include <memory>

#include "vtol/plant/truth.hpp"
#include "vtol/sim/plant_config.hpp"
#include "vtol/sim/plant_types.hpp"
#include "vtol/sim/scenario.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim {

class TiltrotorPlant {
 public:
  // Builds the DART world and sets the scenario's initial condition (solving its trim when
  // it asks for one) and schedules its faults. Throws ConfigError when the description and
  // plant config cannot make a physical body (e.g. arms heavier than the airframe allows)
  // or a requested trim does not exist.
  TiltrotorPlant(const vehicle::VehicleDescription& vehicle, const PlantConfig& config, const Scenario& scenario);
  ~TiltrotorPlant();
  TiltrotorPlant(const TiltrotorPlant&) = delete;
  TiltrotorPlant& operator=(const TiltrotorPlant&) = delete;

  CommandReport apply_command(const ActuatorCommand& command);
  InjectResult inject(const ActuatorFault& fault);
  // A constant external wrench on the airframe (body, about the centre of gravity) until
  // changed: disturbances and tests.
  void set_disturbance(const BodyWrench& wrench);

  void step_control_period();
  void step_physics();

  const plant::VehicleTruth& vehicle_state() const;
  const plant::ActuatorTruth& actuator_state() const;
  const PlantCounters& counters() const;
  const ActuatorCommand& command() const;  // the command in force after checks
  double time_s() const;
  double physics_dt_s() const;
  double control_period_s() const;  // what step_control_period() advances
  const vehicle::VehicleDescription& vehicle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtol::sim

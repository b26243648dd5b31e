// A simulation scenario: seed, duration, initial condition, wind and scheduled actuator
// failures, read from config/sim/*.yaml (see config/sim/README.md for the schema).
//
// Numbers only, checked against the vehicle (actuator names, ranges); the plant applies
// them. The initial condition may ask for a trim, which the plant solves at start.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "vtol/common/config.hpp"
#include "vtol/sim/plant_types.hpp"
#include "vtol/sim/wind.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim {

enum class InitialTrim {
  kNone,    // actuators as listed (unlisted ones 0), state as listed
  kHover,   // hover trim of all rotors; velocity and rates as listed (normally 0)
  kCruise,  // level cruise trim at `airspeed_mps`, rotors tilted fully forward, the ground
            // track along yaw: in a mean wind the nose crabs into it (no sideslip)
};

struct InitialCondition {
  InitialTrim trim = InitialTrim::kNone;
  bool on_ground = false;              // true: resting on the gear, position z and velocity ignored
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_rpy_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
  double airspeed_mps = 0.0;           // cruise trim only
  ActuatorValues actuators = ActuatorValues::Zero();  // trim none only
};

struct Scenario {
  std::string name;
  std::string source_file;
  std::uint64_t seed = 1;
  double duration_s = 10.0;
  InitialCondition initial;
  WindConfig wind;
  std::vector<ActuatorFault> faults;   // injected when the plant starts, each at its time
};

Scenario parse_scenario(const ConfigNode& root, const vehicle::VehicleDescription& vehicle);
Scenario load_scenario(const std::string& path, const vehicle::VehicleDescription& vehicle);

// Checks a fault against the vehicle: kind fits the actuator, value in range.
InjectResult check_fault(const ActuatorFault& fault, const vehicle::VehicleDescription& vehicle);
// Why a fault was refused, in words for a log line or a config error.
const char* describe(InjectResult result);

}  // namespace vtol::sim

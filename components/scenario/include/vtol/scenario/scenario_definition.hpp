// A flight scenario as the stack flies it: which plant scenario (initial condition, seed,
// wind, injected faults: config/sim/*.yaml), which mission the controller flies, and the
// bounds the flight must stay within to pass. Read from config/scenarios/*.yaml.
//
// Schema (paths relative to the repository root, or absolute):
//
//   name: hover_motor_loss                 # required, the file's stem by convention
//   description: one line                  # required
//   sim: config/sim/motor_lost_hover.yaml  # required: plant initial condition, seed, faults
//   duration_s: 20.0                       # optional: run length, default the sim file's
//   files:                                 # optional, each defaults to the repository file
//     vehicle: config/vehicle/tiltrotor.yaml
//     plant: config/sim/plant.yaml
//     sensors: config/sensing/sensors.yaml
//     controller: config/control/tiltrotor.yaml
//     allocation: config/allocation/allocation.yaml
//     identification: config/identification/tiltrotor.yaml
//   mission: { ... }                       # required: control's mission schema (mission.hpp)
//   criteria:                              # see ScenarioCriteria
//     max_attitude_error_deg: 20.0         # required
//     max_altitude_loss_m: 3.0             # required
//     max_cross_track_m: 4.0               # required
//     max_final_position_error_m: 2.0      # required
//     max_recovery_time_s: 15.0            # optional (failure scenarios)
//     require_mission_complete: true       # optional, default true
//     settle_band_fraction: 0.05           # optional: recovery band, fraction of each range
//     settle_window_s: 2.0                 # optional: the final window the band is centred on
//     settle_smoothing_s: 0.5              # optional: commands are judged as moving means
//     settled_attitude_error_deg: 5.0      # optional: attitude error that counts as recovered
//     recovery_window_end_s: 17.0          # optional: recovery judged up to here (default:
//                                          # the end), e.g. before the mission flies on
//     settle_min_thrust_fraction: 0.02     # optional: a tilt counts only while its rotor is
//                                          # commanded more than this fraction of its maximum
//     settle_min_airspeed_mps: 5.0         # optional: surfaces count only above this airspeed
//     command_quality:                     # optional: bounds of the command quality (command_quality.hpp)
//       pre_failure_start_s: 1.0           # optional: the pre-failure phase starts here (after the start-up)
//       limit_tolerance_fraction: 1.0e-3   # optional: "on a limit" within this fraction of the range
//       rotors:                            # optional, likewise tilts and surfaces; every bound optional
//         max_pre_failure_tv_per_s: 50.0   # total variation before the failure, SI units per second
//         max_post_recovery_tv_per_s: 50.0 # total variation after the recovery
//         max_tv_ratio: 3.0                # post-recovery over pre-failure total variation
//         max_spread: 2.0                  # largest standard deviation of one command (judged phase)
//         max_on_limit_fraction: 0.05      # largest share of steps one actuator sits on a limit
//
// The failure knowledge of the "known" runs is not written here: it is the sim file's
// injected faults (fault_schedule.hpp), so the two can never disagree. Unknown keys and
// bad values are ConfigErrors naming file, line and field. Numbers only: flying it is
// ClosedLoop's (or the processes') business, judging it ScenarioJudge's.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "vtol/common/config.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/scenario/command_quality.hpp"

namespace vtol::scenario {

// Optional bounds of one actuator group's command quality (summary.json command_quality).
struct GroupQualityBounds {
  std::optional<double> max_pre_failure_tv_per_s;
  std::optional<double> max_post_recovery_tv_per_s;
  std::optional<double> max_tv_ratio;           // post-recovery / pre-failure total variation
  std::optional<double> max_spread;             // of the judged phase (scenario_judge.hpp)
  std::optional<double> max_on_limit_fraction;  // of the judged phase
};

struct CommandQualityCriteria {
  double pre_failure_start_s = 1.0;         // the start-up transient is not the allocator's steady state
  double limit_tolerance_fraction = 1e-3;   // of an actuator's range: "on a limit"
  std::array<GroupQualityBounds, kActuatorGroupCount> groups;  // by ActuatorGroup
};

// Pass bounds of one scenario. Every metric is judged against its bound (<=).
struct ScenarioCriteria {
  double max_attitude_error_deg = 0.0;      // commanded vs true attitude, whole run
  double max_altitude_loss_m = 0.0;         // below min(altitude at failure, commanded altitude)
  double max_cross_track_m = 0.0;           // horizontal distance from the planned path
  double max_final_position_error_m = 0.0;  // final position vs the mission's end
  std::optional<double> max_recovery_time_s;
  bool require_mission_complete = true;
  double settle_band_fraction = 0.05;       // of each actuator's range
  double settle_window_s = 2.0;
  double settle_smoothing_s = 0.5;
  double settled_attitude_error_deg = 5.0;
  std::optional<double> recovery_window_end_s;
  // Commands without physical effect do not have to settle: a tilt whose rotor is (nearly)
  // stopped, a control surface in (nearly) still air.
  double settle_min_thrust_fraction = 0.02;
  double settle_min_airspeed_mps = 5.0;
  CommandQualityCriteria command_quality;
};

// Files the run reads besides the sim file, repository defaults unless overridden.
struct ScenarioFiles {
  std::string vehicle = "config/vehicle/tiltrotor.yaml";
  std::string plant = "config/sim/plant.yaml";
  std::string sensors = "config/sensing/sensors.yaml";
  std::string controller = "config/control/tiltrotor.yaml";
  std::string allocation = "config/allocation/allocation.yaml";
  std::string identification = "config/identification/tiltrotor.yaml";
  std::string detection = "config/detection/tiltrotor.yaml";   // the detector bank and its processes
};

// How the plant scenario starts, as far as the mission must agree with it.
enum class StartRegime { kOnGround, kHover, kCruise, kOther };

struct ScenarioDefinition {
  std::string name;
  std::string description;
  std::string source_file;
  std::string sim_file;                     // resolved path
  std::optional<double> duration_s;         // override of the sim file's duration
  double sim_duration_s = 0.0;              // the sim file's own duration
  StartRegime start = StartRegime::kOther;  // from the sim file's initial block
  ScenarioFiles files;                      // resolved paths
  control::Mission mission;
  ScenarioCriteria criteria;

  double run_duration_s() const { return duration_s.value_or(sim_duration_s); }
};

// Reads and checks a scenario file: every field, the sim file's existence and start
// (a mission that takes off needs a start on the ground, one that starts in cruise a
// cruise trim, a hover start a rotor-borne first waypoint).
ScenarioDefinition parse_scenario_definition(const ConfigNode& root);
ScenarioDefinition load_scenario_definition(const std::string& path);

// config/scenarios/<name>.yaml of the repository.
std::string scenario_file_for(const std::string& name);

}  // namespace vtol::scenario

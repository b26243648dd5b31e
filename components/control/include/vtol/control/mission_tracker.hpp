// Mission sequencing: which waypoint is active, which flight phase it asks for, and when
// it is done. It turns a Mission into one MissionTarget per control step.
//
// Per action (see mission.hpp): takeoff and hover fly to the waypoint on rotors (hover
// then holds hold_s at rest); transition first turns on the spot to the line's heading,
// then accelerates (PHASE_TRANSITION_TO_FW) until the airspeed reaches the envelope's
// transition airspeed AND the tilt trim has reached the fixed-wing tilt; cruise follows the
// line from the previous waypoint until within the acceptance radius or past the
// waypoint; back_transition decelerates (PHASE_TRANSITION_TO_MC) until the ground speed is
// below back_transition_end_speed_mps with the rotors upright, then holds there; land flies
// above the waypoint, descends (PHASE_LANDING) and declares touchdown when the descent has
// stopped within touchdown_height_m of the waypoint's height (PHASE_GROUND). After the last
// waypoint the target stays (hover: hold; cruise: keep flying the line beyond it).
// It computes no control: the phase laws turn the target into commands.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "vtol/control/controller_config.hpp"
#include "vtol/control/controller_io.hpp"
#include "vtol/control/flight_state.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/control/mission_progress.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

struct MissionTarget {
  FlightPhase phase = FlightPhase::kGround;
  int waypoint_index = -1;                  // -1 before the mission starts or when empty
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();    // point to reach or hold, or
                                                               // the end of the track line
  Eigen::Vector3d line_start_ned_m = Eigen::Vector3d::Zero();  // start of the track line
  double yaw_rad = 0.0;                     // rotor-borne heading
  double airspeed_mps = 0.0;                // transition and cruise target airspeed
  double max_horizontal_speed_mps = 0.0;    // rotor-borne legs
  bool descend = false;                     // landing: descend at the landing speed
};

class MissionTracker {
 public:
  MissionTracker(Mission mission, const ControllerConfig& config, const vehicle::VehicleDescription& vehicle);

  // One step: `tilt_trim_rad` is the controller's current scheduled tilt (a transition is
  // complete only once the rotors are there), `tilt_target_rad` its schedule's target at the
  // present airspeed (a back-transition in a wind of 3 m/s or more never sees the airspeed
  // that asks for upright rotors: it ends once they are where the airspeed asks).
  const MissionTarget& update(const FlightState& state, double tilt_trim_rad, double tilt_target_rad, double dt_s);

  const MissionTarget& target() const { return target_; }
  bool complete() const { return complete_; }
  // Where the mission is after the last update, stamped `time_s`.
  MissionProgress progress(double time_s) const;
  // Before the first update (a restarted controller): the first update continues from
  // `progress` (its waypoint, stage, timer and yaw) instead of starting at the first waypoint.
  void resume(const MissionProgress& progress) { resume_ = progress; }
  const Mission& mission() const { return mission_; }

 private:
  enum class Stage { kApproach, kActive };
  void activate(std::size_t index, const FlightState& state);
  void enter_active(const Waypoint& wp);
  void start(const FlightState& state);
  void advance(const FlightState& state);
  void finish(const FlightState& state);
  bool at_rest_near(const FlightState& state, const Eigen::Vector3d& point, double radius_m) const;

  Mission mission_;
  MultirotorConfig multirotor_;
  LandingConfig landing_;
  TransitionConfig transition_;
  double transition_airspeed_mps_;
  double cruise_airspeed_mps_;
  std::size_t index_ = 0;
  bool started_ = false;
  bool complete_ = false;
  Stage stage_ = Stage::kApproach;
  double timer_s_ = 0.0;
  double yaw_hold_rad_ = 0.0;
  MissionTarget target_;
  std::optional<MissionProgress> resume_;
};

}  // namespace vtol::control

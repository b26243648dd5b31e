// The flight controller: one call of step() per control step turns a sensor estimate into
// the body wrench the actuators must make and the commanded motion (the contract, frames
// and per-phase meaning are in controller_io.hpp).
//
//   SensorEstimate -> check (reject, count, hold) -> navigation filter (GNSS + accelerometer)
//     -> FlightState (+ airframe aero estimate)
//     -> MissionTracker (phase, target) -> phase law (rotor-borne or wing-borne)
//     -> attitude/rate loop -> moment minus airframe aero moment, saturated
//     -> tilt schedule -> ControllerOutput
//
// Time advances by config.dt_s per accepted sample; there is no clock inside. The node
// fills the topic headers. It does not allocate per step (the mission is copied once).
// Not copyable: the phase laws refer to the controller's own aero estimate.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "vtol/control/airframe_aero_estimate.hpp"
#include "vtol/control/attitude_blend.hpp"
#include "vtol/control/attitude_controller.hpp"
#include "vtol/control/controller_config.hpp"
#include "vtol/control/controller_io.hpp"
#include "vtol/control/flight_state.hpp"
#include "vtol/control/controller_memory.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/control/mission_tracker.hpp"
#include "vtol/control/attitude_filter.hpp"
#include "vtol/control/navigation_filter.hpp"
#include "vtol/control/rotor_borne_law.hpp"
#include "vtol/control/sensor_check.hpp"
#include "vtol/control/tilt_schedule.hpp"
#include "vtol/control/wind_estimate.hpp"
#include "vtol/control/wing_borne_law.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

struct ControllerStatus {
  std::uint64_t samples_accepted = 0;
  std::uint64_t samples_rejected = 0;
  std::array<std::uint64_t, kSampleVerdictCount> rejected_by_verdict{};  // by SampleVerdict
  std::uint64_t airspeed_substituted = 0;               // airspeed invalid: ground speed used
  std::uint64_t outputs_withheld = 0;                   // a non-finite command was computed
                                                        // and the last good one held instead
  std::uint32_t consecutive_rejections = 0;
  SampleVerdict last_rejection = SampleVerdict::kGood;
  FlightPhase phase = FlightPhase::kGround;
  int waypoint_index = -1;
  bool mission_complete = false;
};

class FlightController {
 public:
  FlightController(const ControllerConfig& config, const vehicle::VehicleDescription& vehicle, Mission mission);
  FlightController(const FlightController&) = delete;
  FlightController& operator=(const FlightController&) = delete;

  // One control step. Returns the output to publish: this step's, or the last good one
  // when the sample is rejected (status() says why). The step covers the whole control
  // steps since the last sample taken (sample.time_s), up to max_sample_gap_s.
  const ControllerOutput& step(const SensorEstimate& sample);

  // Optional saturation feedback: the moment the allocator could not deliver on its last
  // step (desired minus achieved, body FRD), e.g. from AllocationStatus. It holds until the
  // next call; where it exceeds moment_saturation_tolerance_nm the rate integrators do not
  // grow further in that direction. Without it the controller runs as before.
  void set_unallocated_moment(const Eigen::Vector3d& unallocated_moment_body_nm);

  const ControllerOutput& output() const { return output_; }
  const ControllerStatus& status() const { return status_; }
  const MissionTracker& mission() const { return tracker_; }
  // A restarted controller: continue the mission from `progress` (MissionTracker::resume).
  void resume_mission(const MissionProgress& progress) { tracker_.resume(progress); }
  // What it has learnt now (controller_memory.hpp). A restarted controller takes over a dead
  // one's of `age_s` ago before its first step: the navigation estimate at once, the laws'
  // integrators after that step's phase start (which would zero them).
  ControllerMemory memory() const;
  void restore_memory(const ControllerMemory& memory, double age_s);
  const FlightState& state() const { return state_; }
  double dt_s() const { return config_.dt_s; }

 private:
  void derive_state(const SensorEstimate& sample, double dt_s);
  double step_time_s(double sample_time_s) const;
  void on_phase_change(FlightPhase from, FlightPhase to, const MissionTarget& target);

  ControllerConfig config_;
  double gravity_mps2_;
  AirframeAeroEstimate aero_;
  NavigationFilter navigation_;
  AttitudeFilter attitude_estimate_;
  WindEstimate wind_;
  MissionTracker tracker_;
  RotorBorneLaw rotor_borne_;
  WingBorneLaw wing_borne_;
  AttitudeController attitude_;
  LatencyPredictor latency_;
  Eigen::Matrix3d inertia_kgm2_;
  Eigen::Matrix3d inertia_inverse_kgm2_;  // (kg m^2)^-1
  TiltSchedule tilt_;
  FlightState state_;
  FlightPhase phase_ = FlightPhase::kGround;
  bool started_ = false;
  double last_sample_time_s_ = 0.0;  // of the last sample taken
  std::optional<ControllerMemory> restored_memory_;  // the integrators to apply at the first step
  ControllerOutput output_;
  ControllerStatus status_;
  Eigen::Vector3d unallocated_moment_body_nm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d clamped_positive_ = Eigen::Vector3d::Zero();  // last step's own moment limit
  Eigen::Vector3d clamped_negative_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond last_attitude_setpoint_ = Eigen::Quaterniond::Identity();  // the previous step's law's
  AttitudeBlend hover_entry_;  // from the back-transition's attitude into the multirotor law's
};

}  // namespace vtol::control

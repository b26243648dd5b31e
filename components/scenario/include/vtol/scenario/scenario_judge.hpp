// The judge of a flown scenario: fed once per control step with the plant's truth, the
// controller's ControlSetpoint and the actuator command of that step, it keeps the metrics
// and, at the end, gives the summary and the per-criterion verdicts (summary.json).
//
//   ScenarioJudge judge(definition.criteria, definition.mission, vehicle, failure_time_s, duration_s, dt_s,
//                       failed_actuator_mask(faults));
//   every step k:  judge.update(t_k, truth_k, setpoint_k, command_k);
//   at the end:    const ScenarioSummary s = judge.summary();  write to_json(s, "known").
//
// Metrics (all over the whole run unless said otherwise):
//   crashed                 the plant's latched crash flag (impact, flip, airframe contact)
//   max_attitude_error_deg  rotation angle between the commanded and the true attitude
//   altitude_loss_m         largest drop below min(h_ref, h_cmd), h_ref the true altitude at
//                           the failure onset (or at the start), h_cmd the commanded
//                           altitude, counted from the onset in the phases that hold an
//                           altitude (not ground, not landing: there the command follows
//                           the vehicle)
//   max_cross_track_m       horizontal distance from the planned path (planned_path.hpp)
//   final_position_error_m  last position vs the mission's end (planned_path.hpp)
//   mission_complete        every waypoint reached in order (planned_path.hpp)
//   recovery_time_s         after the failure onset t_f, within the recovery window
//                           [t_f, t_end] (t_end = recovery_window_end_s or the end of the
//                           run): the time from t_f until, for good, (a) every effective
//                           actuator command, as its moving mean over settle_smoothing_s
//                           (allocation chatter at the control rate is not a change of
//                           configuration; the paper's convergence is the trend), stays within +-band of its mean over the
//                           window's last settle_window_s, band = settle_band_fraction x the
//                           actuator's range, and (b) the attitude error stays within
//                           settled_attitude_error_deg. Effective: rotors always; a tilt
//                           while its rotor is commanded above settle_min_thrust_fraction
//                           of its maximum; a surface while the airspeed is above
//                           settle_min_airspeed_mps (a command without physical effect need
//                           not settle). Recovered only without a crash and if that happens
//                           at least two settle windows before t_end (the band then holds for
//                           a whole window before the one that sets it, so a command still
//                           drifting at the end does not count as settled); otherwise (and
//                           without a failure) there is no recovery time.
//   command_quality         per actuator group, total variation per second, spread and share
//                           of steps on a limit (command_quality.hpp) in two phases: pre-failure
//                           from command_quality.pre_failure_start_s to the onset (the whole run
//                           from then on without a failure) and post-recovery from the
//                           recovery (onset + recovery_time_s) to the end of the recovery
//                           window (none when not recovered). `spread` and `on_limit_fraction`
//                           are judged in the post-recovery phase of a failure run, in the
//                           pre-failure phase of a run without one. The actuators the scenario
//                           fails are not judged from the onset on.
// It reads no clock and no file; memory for the post-failure history is reserved up front.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vtol/control/controller_io.hpp"
#include "vtol/control/mission.hpp"
#include "vtol/plant/truth.hpp"
#include "vtol/scenario/command_quality.hpp"
#include "vtol/scenario/planned_path.hpp"
#include "vtol/scenario/scenario_definition.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::scenario {

struct CriterionVerdict {
  const char* criterion = "";   // the criteria key, e.g. "max_attitude_error_deg"
  double value = 0.0;           // the measured metric (NaN: not measured)
  double bound = 0.0;
  bool passed = false;
};

struct CommandQualitySummary {
  bool after_failure = false;  // the run has a failure: the post-recovery phase is the judged one
  PhaseQuality pre_failure{};
  PhaseQuality post_recovery{};  // NaN throughout when there is no recovery
  const PhaseQuality& judged() const { return after_failure ? post_recovery : pre_failure; }
  // Post-recovery over pre-failure total variation (0 when both are 0, infinite when only the
  // pre-failure one is).
  double tv_ratio(ActuatorGroup group) const;
};

struct ScenarioSummary {
  bool passed = false;
  bool crashed = false;
  double crash_time_s = 0.0;                // NaN unless crashed
  double duration_s = 0.0;                  // simulated time judged
  double failure_time_s = 0.0;              // NaN without a failure
  double max_attitude_error_deg = 0.0;
  double max_attitude_error_time_s = 0.0;
  double altitude_loss_m = 0.0;
  double max_cross_track_m = 0.0;
  double final_position_error_m = 0.0;
  bool mission_complete = false;
  int waypoints_reached = 0;
  int waypoint_count = 0;
  std::optional<double> recovery_time_s;    // none: no failure, crashed, or not settled
  std::optional<double> command_settle_time_s;   // part (a), from the onset
  std::optional<double> attitude_settle_time_s;  // part (b), from the onset
  CommandQualitySummary command_quality;
  std::vector<CriterionVerdict> verdicts;
};

class ScenarioJudge {
 public:
  // `failure_time_s` NaN when the scenario injects no failure; `expected_duration_s` sizes
  // the post-failure history (it grows beyond that only if the run is longer);
  // `failed_actuators` (bit i: actuator i) the actuators the scenario fails
  // (failed_actuator_mask of its fault schedule), not judged for command quality after the onset.
  ScenarioJudge(const ScenarioCriteria& criteria, const control::Mission& mission, const vehicle::VehicleDescription& vehicle,
                double failure_time_s, double expected_duration_s, double control_dt_s, std::uint32_t failed_actuators = 0);

  void update(double time_s, const plant::VehicleTruth& truth, const control::ControlSetpoint& setpoint,
              const plant::ActuatorValues& command);

  ScenarioSummary summary() const;
  int samples() const { return samples_; }
  // Attitude error of the last sample, deg.
  double last_attitude_error_deg() const { return last_attitude_error_deg_; }

 private:
  struct SettleRow {
    double time_s;
    double attitude_error_deg;
    std::uint32_t effective_mask;  // bit i: command i has a physical effect in this row
    plant::ActuatorValues command;
  };
  std::uint32_t effective_mask(const plant::VehicleTruth& truth, const plant::ActuatorValues& command) const;
  void settle_times(ScenarioSummary& s) const;
  void command_quality(ScenarioSummary& s) const;
  void quality_verdicts(ScenarioSummary& s) const;

  ScenarioCriteria criteria_;
  control::Mission mission_;
  int actuator_count_;
  plant::ActuatorValues range_ = plant::ActuatorValues::Zero();
  std::vector<vehicle::ActuatorInfo> actuators_;
  std::vector<double> rotor_max_thrust_n_;
  std::vector<int> rotor_thrust_index_;
  double failure_time_s_;
  std::optional<PlannedPath> path_;
  std::vector<SettleRow> history_;  // from the failure onset on
  std::uint32_t all_actuators_ = 0;
  std::uint32_t failed_actuators_ = 0;
  CommandQualityMeter pre_failure_quality_;

  int samples_ = 0;
  double time_s_ = 0.0;
  bool crashed_ = false;
  double crash_time_s_ = 0.0;
  bool reference_set_ = false;
  double reference_altitude_m_ = 0.0;
  double max_attitude_error_deg_ = 0.0;
  double max_attitude_error_time_s_ = 0.0;
  double last_attitude_error_deg_ = 0.0;
  double altitude_loss_m_ = 0.0;
  double max_cross_track_m_ = 0.0;
  Eigen::Vector3d last_position_ned_m_ = Eigen::Vector3d::Zero();
};

// Rotation angle between a commanded attitude (ZYX Euler) and the true attitude, deg.
double attitude_error_deg(const Eigen::Vector3d& commanded_euler_rpy_rad, const Eigen::Quaterniond& attitude_body_to_ned);

// summary.json: every ScenarioSummary field (NaN and absent optionals as null), the
// scenario name and the knowledge mode ("known", "unaware" or "nominal").
// `extra_fields` (key, JSON value) are written after the judge's own, before the criteria.
std::string to_json(const ScenarioSummary& summary, const std::string& scenario_name, const std::string& knowledge,
                    const std::vector<std::pair<std::string, std::string>>& extra_fields = {});

}  // namespace vtol::scenario

// Scenario metrics and verdicts (see scenario_judge.hpp).
#include "vtol/scenario/scenario_judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "json_text.hpp"

namespace vtol::scenario {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

bool holds_altitude(control::FlightPhase phase) {
  return phase != control::FlightPhase::kGround && phase != control::FlightPhase::kLanding;
}

}  // namespace

double attitude_error_deg(const Eigen::Vector3d& commanded_euler_rpy_rad, const Eigen::Quaterniond& attitude_body_to_ned) {
  const Eigen::Quaterniond error = plant::attitude_from_euler_rpy(commanded_euler_rpy_rad).conjugate() * attitude_body_to_ned;
  const double w = std::min(1.0, std::abs(error.normalized().w()));
  return 2.0 * std::acos(w) * kRadToDeg;
}

ScenarioJudge::ScenarioJudge(const ScenarioCriteria& criteria, const control::Mission& mission,
                             const vehicle::VehicleDescription& vehicle, double failure_time_s, double expected_duration_s,
                             double control_dt_s, std::uint32_t failed_actuators)
    : criteria_(criteria),
      mission_(mission),
      actuator_count_(vehicle.actuator_count()),
      actuators_(vehicle.actuators),
      failure_time_s_(failure_time_s),
      all_actuators_(actuator_count_ >= 32 ? ~0u : (1u << actuator_count_) - 1u),
      failed_actuators_(failed_actuators),
      pre_failure_quality_(vehicle.actuators, criteria.command_quality.limit_tolerance_fraction) {
  for (int i = 0; i < actuator_count_; ++i) range_[i] = vehicle.actuators[i].max - vehicle.actuators[i].min;
  for (int r = 0; r < vehicle.rotor_count(); ++r) {
    rotor_max_thrust_n_.push_back(vehicle.rotors[r].max_thrust_n);
    rotor_thrust_index_.push_back(vehicle.thrust_index(r));
  }
  if (std::isfinite(failure_time_s_)) {
    const double rows = std::max(0.0, expected_duration_s - failure_time_s_) / control_dt_s + 2.0;
    history_.reserve(static_cast<std::size_t>(rows));
  }
}

void ScenarioJudge::update(double time_s, const plant::VehicleTruth& truth, const control::ControlSetpoint& setpoint,
                           const plant::ActuatorValues& command) {
  if (!path_) path_.emplace(mission_, truth.position_ned_m);
  ++samples_;
  time_s_ = time_s;
  last_position_ned_m_ = truth.position_ned_m;
  if (truth.crashed && !crashed_) {
    crashed_ = true;
    crash_time_s_ = time_s;
  }

  const double attitude_error = scenario::attitude_error_deg(setpoint.euler_rpy_rad, truth.attitude_body_to_ned);
  last_attitude_error_deg_ = attitude_error;
  if (attitude_error > max_attitude_error_deg_) {
    max_attitude_error_deg_ = attitude_error;
    max_attitude_error_time_s_ = time_s;
  }
  max_cross_track_m_ = std::max(max_cross_track_m_, path_->cross_track_m(truth.position_ned_m));
  path_->update_progress(truth.position_ned_m, truth.on_ground, truth.crashed);

  // Altitude: from the failure onset (or the start) on, against the lower of where the
  // vehicle was then and where it is told to be.
  const bool evaluating = !std::isfinite(failure_time_s_) || time_s >= failure_time_s_;
  const double altitude_m = -truth.position_ned_m.z();
  if (evaluating && !reference_set_) {
    reference_set_ = true;
    reference_altitude_m_ = altitude_m;
  }
  if (evaluating && holds_altitude(setpoint.phase)) {
    altitude_loss_m_ = std::max(altitude_loss_m_, std::min(reference_altitude_m_, setpoint.altitude_m) - altitude_m);
  }
  if (time_s >= criteria_.command_quality.pre_failure_start_s && !(time_s >= failure_time_s_)) {
    pre_failure_quality_.add(time_s, command, all_actuators_);
  }
  const bool in_recovery_window = time_s <= criteria_.recovery_window_end_s.value_or(std::numeric_limits<double>::infinity());
  if (std::isfinite(failure_time_s_) && time_s >= failure_time_s_ && in_recovery_window) {
    history_.push_back({time_s, attitude_error, effective_mask(truth, command), command});
  }
}

std::uint32_t ScenarioJudge::effective_mask(const plant::VehicleTruth& truth, const plant::ActuatorValues& command) const {
  std::uint32_t mask = 0;
  for (int i = 0; i < actuator_count_; ++i) {
    const vehicle::ActuatorInfo& a = actuators_[i];
    bool effective = true;
    if (a.kind == vehicle::ActuatorKind::kTilt) {
      effective = command[rotor_thrust_index_[a.component]] > criteria_.settle_min_thrust_fraction * rotor_max_thrust_n_[a.component];
    } else if (a.kind == vehicle::ActuatorKind::kSurface) {
      effective = truth.airspeed_mps > criteria_.settle_min_airspeed_mps;
    }
    if (effective) mask |= 1u << i;
  }
  return mask;
}

void ScenarioJudge::settle_times(ScenarioSummary& s) const {
  if (history_.empty() || crashed_) return;
  const double end_s = history_.back().time_s;
  const double window_start_s = end_s - criteria_.settle_window_s;
  if (history_.front().time_s > window_start_s - criteria_.settle_window_s) return;  // too short after the onset

  // Trailing moving means of the commands (rows are one control step apart).
  const std::size_t n = history_.size();
  const double step_s = n > 1 ? (end_s - history_.front().time_s) / static_cast<double>(n - 1) : 1.0;
  const std::size_t span = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(criteria_.settle_smoothing_s / step_s)));
  std::vector<plant::ActuatorValues> smoothed(n);
  plant::ActuatorValues sum = plant::ActuatorValues::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    sum += history_[k].command;
    if (k >= span) sum -= history_[k - span].command;
    smoothed[k] = sum / static_cast<double>(std::min(k + 1, span));
  }

  plant::ActuatorValues mean = plant::ActuatorValues::Zero();
  int rows = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (history_[k].time_s < window_start_s) continue;
    mean += smoothed[k];
    ++rows;
  }
  mean /= rows;
  const plant::ActuatorValues band = criteria_.settle_band_fraction * range_;

  // Last row outside the band (commands) or above the settled attitude error; settled from
  // the row after it.
  std::size_t command_settled = 0, attitude_settled = 0;
  for (std::size_t k = n; k-- > 0;) {
    const SettleRow& r = history_[k];
    bool outside = false;
    for (int i = 0; i < actuator_count_; ++i) {
      outside = outside || ((r.effective_mask >> i & 1u) && std::abs(smoothed[k][i] - mean[i]) > band[i]);
    }
    if (outside && command_settled == 0) command_settled = k + 1;
    if (r.attitude_error_deg > criteria_.settled_attitude_error_deg && attitude_settled == 0) attitude_settled = k + 1;
    if (command_settled && attitude_settled) break;
  }
  const auto time_from_onset = [&](std::size_t row) {
    return row >= history_.size() ? end_s - failure_time_s_ : history_[row].time_s - failure_time_s_;
  };
  s.command_settle_time_s = time_from_onset(command_settled);
  s.attitude_settle_time_s = time_from_onset(attitude_settled);
  const double settled_s = std::max(*s.command_settle_time_s, *s.attitude_settle_time_s);
  if (failure_time_s_ + settled_s <= window_start_s - criteria_.settle_window_s) s.recovery_time_s = settled_s;
}

double CommandQualitySummary::tv_ratio(ActuatorGroup group) const {
  const double pre = pre_failure.groups[static_cast<int>(group)].tv_per_s;
  const double post = post_recovery.groups[static_cast<int>(group)].tv_per_s;
  if (pre == 0.0) return post == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return post / pre;
}

void ScenarioJudge::command_quality(ScenarioSummary& s) const {
  CommandQualitySummary& q = s.command_quality;
  q.after_failure = std::isfinite(failure_time_s_);
  q.pre_failure = pre_failure_quality_.result();
  // The post-recovery phase replays the history from the recovery on.
  CommandQualityMeter meter(actuators_, criteria_.command_quality.limit_tolerance_fraction);
  if (s.recovery_time_s) {
    const double from_s = failure_time_s_ + *s.recovery_time_s;
    for (const SettleRow& r : history_) {
      if (r.time_s >= from_s - 1e-9) meter.add(r.time_s, r.command, all_actuators_ & ~failed_actuators_);
    }
  }
  q.post_recovery = meter.result();
}

void ScenarioJudge::quality_verdicts(ScenarioSummary& s) const {
  // Verdict names are static: one per group and bound.
  static const char* const kNames[kActuatorGroupCount][5] = {
      {"command_quality.rotors.max_pre_failure_tv_per_s", "command_quality.rotors.max_post_recovery_tv_per_s",
       "command_quality.rotors.max_tv_ratio", "command_quality.rotors.max_spread", "command_quality.rotors.max_on_limit_fraction"},
      {"command_quality.tilts.max_pre_failure_tv_per_s", "command_quality.tilts.max_post_recovery_tv_per_s",
       "command_quality.tilts.max_tv_ratio", "command_quality.tilts.max_spread", "command_quality.tilts.max_on_limit_fraction"},
      {"command_quality.surfaces.max_pre_failure_tv_per_s", "command_quality.surfaces.max_post_recovery_tv_per_s",
       "command_quality.surfaces.max_tv_ratio", "command_quality.surfaces.max_spread",
       "command_quality.surfaces.max_on_limit_fraction"}};
  const CommandQualitySummary& q = s.command_quality;
  for (int g = 0; g < kActuatorGroupCount; ++g) {
    const GroupQualityBounds& b = criteria_.command_quality.groups[g];
    const double values[5] = {q.pre_failure.groups[g].tv_per_s, q.post_recovery.groups[g].tv_per_s,
                              q.tv_ratio(static_cast<ActuatorGroup>(g)), q.judged().groups[g].spread,
                              q.judged().groups[g].on_limit_fraction};
    const std::optional<double>* bounds[5] = {&b.max_pre_failure_tv_per_s, &b.max_post_recovery_tv_per_s, &b.max_tv_ratio,
                                              &b.max_spread, &b.max_on_limit_fraction};
    for (int k = 0; k < 5; ++k) {
      if (*bounds[k]) s.verdicts.push_back({kNames[g][k], values[k], **bounds[k], std::isfinite(values[k]) && values[k] <= **bounds[k]});
    }
  }
}

ScenarioSummary ScenarioJudge::summary() const {
  ScenarioSummary s;
  s.crashed = crashed_;
  s.crash_time_s = crashed_ ? crash_time_s_ : kNaN;
  s.duration_s = time_s_;
  s.failure_time_s = failure_time_s_;
  s.max_attitude_error_deg = max_attitude_error_deg_;
  s.max_attitude_error_time_s = max_attitude_error_time_s_;
  s.altitude_loss_m = std::max(0.0, altitude_loss_m_);
  s.max_cross_track_m = max_cross_track_m_;
  s.final_position_error_m = path_ ? path_->final_position_error_m(last_position_ned_m_) : kNaN;
  s.waypoints_reached = path_ ? path_->waypoints_reached() : 0;
  s.waypoint_count = static_cast<int>(mission_.waypoints.size());
  s.mission_complete = path_ && path_->complete() && !crashed_;
  settle_times(s);
  command_quality(s);

  const ScenarioCriteria& c = criteria_;
  const auto at_most = [&](const char* name, double value, double bound) {
    s.verdicts.push_back({name, value, bound, std::isfinite(value) && value <= bound});
  };
  s.verdicts.push_back({"no_crash", crashed_ ? 1.0 : 0.0, 0.0, !crashed_});
  at_most("max_attitude_error_deg", s.max_attitude_error_deg, c.max_attitude_error_deg);
  at_most("max_altitude_loss_m", s.altitude_loss_m, c.max_altitude_loss_m);
  at_most("max_cross_track_m", s.max_cross_track_m, c.max_cross_track_m);
  at_most("max_final_position_error_m", s.final_position_error_m, c.max_final_position_error_m);
  if (c.require_mission_complete) {
    s.verdicts.push_back({"mission_complete", static_cast<double>(s.waypoints_reached), static_cast<double>(s.waypoint_count),
                          s.mission_complete});
  }
  if (c.max_recovery_time_s) at_most("max_recovery_time_s", s.recovery_time_s.value_or(kNaN), *c.max_recovery_time_s);
  quality_verdicts(s);
  s.passed = std::all_of(s.verdicts.begin(), s.verdicts.end(), [](const CriterionVerdict& v) { return v.passed; });
  return s;
}

using json::boolean;
using json::number;
using json::quoted;

std::string to_json(const ScenarioSummary& s, const std::string& scenario_name, const std::string& knowledge,
                    const std::vector<std::pair<std::string, std::string>>& extra_fields) {
  std::string j = "{\n";
  const auto field = [&](const char* key, const std::string& value) { j += "  \"" + std::string(key) + "\": " + value + ",\n"; };
  field("scenario", quoted(scenario_name));
  field("knowledge", quoted(knowledge));
  field("passed", boolean(s.passed));
  field("crashed", boolean(s.crashed));
  field("crash_time_s", number(s.crash_time_s));
  field("duration_s", number(s.duration_s));
  field("failure_time_s", number(s.failure_time_s));
  field("max_attitude_error_deg", number(s.max_attitude_error_deg));
  field("max_attitude_error_time_s", number(s.max_attitude_error_time_s));
  field("altitude_loss_m", number(s.altitude_loss_m));
  field("max_cross_track_m", number(s.max_cross_track_m));
  field("final_position_error_m", number(s.final_position_error_m));
  field("recovery_time_s", number(s.recovery_time_s));
  field("command_settle_time_s", number(s.command_settle_time_s));
  field("attitude_settle_time_s", number(s.attitude_settle_time_s));
  field("mission_complete", boolean(s.mission_complete));
  field("waypoints_reached", std::to_string(s.waypoints_reached));
  field("waypoint_count", std::to_string(s.waypoint_count));
  for (const auto& [key, value] : extra_fields) field(key.c_str(), value);
  const CommandQualitySummary& q = s.command_quality;
  const auto window = [](const PhaseQuality& p) { return "[" + number(p.start_s) + ", " + number(p.end_s) + "]"; };
  j += "  \"command_quality\": {\n    \"pre_failure_window_s\": " + window(q.pre_failure) + ",\n    \"post_recovery_window_s\": " +
       window(q.post_recovery) + ",\n    \"judged_phase\": " + quoted(q.after_failure ? "post_recovery" : "pre_failure") + ",\n";
  for (int g = 0; g < kActuatorGroupCount; ++g) {
    const GroupQuality &pre = q.pre_failure.groups[g], &post = q.post_recovery.groups[g], &judged = q.judged().groups[g];
    j += "    " + quoted(group_name(static_cast<ActuatorGroup>(g))) + ": {\"pre_failure_tv_per_s\": " + number(pre.tv_per_s) +
         ", \"post_recovery_tv_per_s\": " + number(post.tv_per_s) +
         ", \"tv_ratio\": " + number(q.tv_ratio(static_cast<ActuatorGroup>(g))) + ", \"spread\": " + number(judged.spread) +
         ", \"on_limit_fraction\": " + number(judged.on_limit_fraction) + ", \"pre_failure_spread\": " + number(pre.spread) +
         ", \"pre_failure_on_limit_fraction\": " + number(pre.on_limit_fraction) + "}" + (g + 1 < kActuatorGroupCount ? ",\n" : "\n");
  }
  j += "  },\n";
  j += "  \"criteria\": [\n";
  for (std::size_t i = 0; i < s.verdicts.size(); ++i) {
    const CriterionVerdict& v = s.verdicts[i];
    j += "    {\"criterion\": " + quoted(v.criterion) + ", \"value\": " + number(v.value) + ", \"bound\": " + number(v.bound) +
         ", \"passed\": " + boolean(v.passed) + "}" + (i + 1 < s.verdicts.size() ? ",\n" : "\n");
  }
  j += "  ]\n}\n";
  return j;
}

}  // namespace vtol::scenario

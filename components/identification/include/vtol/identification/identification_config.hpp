// Thresholds and windows of the fault identifier, read from config/identification/*.yaml.
// Plain numbers; what they mean is in the file's comments and docs/IDENTIFICATION.md. Every
// field is required; a missing, unknown or out-of-range field is a ConfigError naming file,
// line and field.
#pragma once

#include <string>

#include "vtol/common/config.hpp"

namespace vtol::identification {

struct RotorLossConfig {
  double min_expected_thrust_n;
  double max_thrust_ratio;
  double lost_below_ratio;
  double persistence_s;
  double value_update;
};

struct ServoLockConfig {
  double min_disagreement_rad;
  double persistence_s;
  double value_update_rad;
  double value_time_constant_s;
};

// One residual path's trigger and fit (the wing-borne `residual` block and the rotor-borne
// `hover_residual` block have the same keys for these).
struct ResidualConfig {
  std::string block;                // "residual" or "hover_residual": for error messages
  double window_s;
  Eigen::Vector3d force_scale_n;    // body x, y, z
  Eigen::Vector3d moment_scale_nm;
  double baseline_time_constant_s;
  double baseline_delay_s;
  double trigger_threshold;
  double trigger_persistence_s;
  double fit_window_s;
  double max_fit_window_s;
  double min_explained_fraction;
  double min_confidence;
  double lock_range_margin_rad;
  double loss_efficiency_margin;
  double rearm_hold_s;
  bool wind_hypotheses = false;     // an unseen gust competes with the actuators (signature_fit.hpp)
  bool resume_after_dropped_fit = false;  // re-arm at once from the residual as it is (else
                                          // rearm_hold_s and a baseline warm-up)
  // A fit naming another actuator than those already named (a second failure) is accepted
  // only on more evidence: after a failure the vehicle flies near saturation, where the
  // effectiveness model is poorest, and two failures within a flight are far rarer than one.
  struct FurtherFault {
    double fit_window_s = 0.0;            // fitted over at least this long
    double min_explained_fraction = 0.0;  // ... and accepted only above these
    double min_confidence = 0.0;
  } further_fault;
  // A fitted loss leaving more than this is no loss (feedback.rotor_loss.max_thrust_ratio:
  // what the feedback path cannot see either; a fit of a gust as "efficiency 1" is none).
  double max_loss_efficiency = 1.0;
  // Wing-borne block only (the airframe estimate's fade is the same in both paths).
  double min_airspeed_mps = 0.0;
  double aero_fade_start_mps = 0.0;
  double aero_fade_full_mps = 0.0;
  // The airframe estimate's flow is the GNSS velocity less a horizontal wind learned over
  // this time constant (control::WindEstimate: pitot along the nose); 0: no wind learned.
  double wind_time_constant_s = 0.0;
};

// When the rotor-borne path runs, and how it follows a value it reported.
struct HoverGateConfig {
  double max_ground_speed_mps;      // rotor-borne: GNSS ground speed below this
  double min_thrust_to_weight;      // on the ground: expected vertical rotor thrust / weight below
  double ground_min_specific_force_ratio;  // ... and specific force / g at least this
  double contact_min_support_to_weight;    // or (specific force x mass - expected vertical
                                           // rotor thrust) / weight at least this: a touchdown
  double min_height_m;              // above the ground level seen on the ground (if any)
  double height_time_constant_s;    // GNSS altitude low-pass
  double follow_time_constant_s;    // a reported value refitted over this (exponential)
  double follow_duration_s;         // ... for this long after the first report at most,
  double follow_settle_s;           // ... until it moved less than an update over this
  double follow_update_rad;         // stuck angle re-reported when it moves this much
  double follow_update_efficiency;  // efficiency re-reported when it moves this much
};

// How the detectors' alarms join the residual paths (the `alarms` block).
struct AlarmFusionConfig {
  bool enabled = false;
  double window_s = 0.0;                             // an alarm this recent corroborates a fit
  double start_fraction = 0.0;                       // an unused raise starts a fit at this x trigger_threshold
};

struct IdentificationConfig {
  std::string source_file;
  RotorLossConfig rotor_loss;
  ServoLockConfig servo_lock;
  ResidualConfig residual;        // wing-borne
  ResidualConfig hover_residual;  // rotor-borne
  HoverGateConfig hover;
  AlarmFusionConfig alarms;
};

IdentificationConfig parse_identification_config(const ConfigNode& root);
IdentificationConfig load_identification_config(const std::string& path);

// The repository's file, relative to the source root.
constexpr const char* kDefaultIdentificationFile = "config/identification/tiltrotor.yaml";

}  // namespace vtol::identification

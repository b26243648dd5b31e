// The fault identifier: fed once per control step with what the vehicle measures and the
// command the actuators were following, it names failed actuators, their kind and value,
// and keeps the current identified fault set (idl/fault.idl FaultReport's content).
//
//   command -> ActuatorLagModel -> expected actuator state
//   feedback (valid) vs expected          -> FeedbackMonitor   -> LOSS / LOCK, that actuator
//   measured wrench - explained wrench    -> ResidualTrigger  -> SignatureFit over the
//     (actuators without valid feedback,      candidates without feedback -> best hypothesis
//      two paths, each with its own windows,
//      scales and thresholds: wing-borne,
//      airspeed >= min; rotor-borne, slow,
//      thrust-borne and off the ground)
//
// Actuators with valid feedback enter the residual at their measured value, so their own
// failures do not disturb the residual path; an identified actuator enters at its
// identified state. Reports are latched (never withdrawn); a value is refreshed as the
// evidence settles (a servo still slewing to where it stuck, a rotor spinning down).
// Wing-borne every actuator without feedback is a candidate; rotor-borne only rotors and
// tilts (in hover the surfaces move no air), and a value the rotor-borne path reported is
// refitted for a while and re-reported as it settles (a tilt still slewing to where it
// stuck). In transition (between the two speeds), near the ground and rotor-idle the
// residual paths sleep (docs/IDENTIFICATION.md). The detectors' alarms (on_alarm) join the
// residual paths: a raise no fit has used may start one on a change below the trigger's
// threshold, and a fault named near an alarm carries the detector_alarm evidence bit
// (AlarmEvidence).
// Non-finite samples are rejected and counted, never used.
#pragma once

#include "vtol/control/wind_estimate.hpp"
#include "vtol/identification/alarm_evidence.hpp"
#include "vtol/identification/feedback_monitor.hpp"
#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/identification/residual_trigger.hpp"
#include "vtol/identification/signature_fit.hpp"
#include "vtol/identification/wrench_residual.hpp"
#include "vtol/vehicle/actuator_lag.hpp"

namespace vtol::identification {

// What the identifier is doing, for logs, traces and tests.
struct IdentifierDiagnostics {
  bool residual_active = false;     // a residual path's window full (either path)
  bool hover_active = false;        // ... the rotor-borne one
  double change_norm = 0.0;         // weighted norm of residual - baseline
  bool fitting = false;             // a trigger fired, hypotheses being fitted
  int triggers = 0;                 // how often the residual trigger fired
  int alarm_starts = 0;             // ... of them, fits an alarm's raise started below the threshold
  int dropped_fits = 0;             // triggers no hypothesis explained
  int wind_explained_fits = 0;      // ... of them, fits an unseen wind change explained best
  int further_fault_drops = 0;      // ... of them, fits that named a second actuator on too little evidence
  FitDecision last_decision;        // of the latest finished fit
  std::uint64_t rejected_samples = 0;
};

class FaultIdentifier {
 public:
  static inline const Wrench kNoResidual = Wrench::Zero();
  FaultIdentifier(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config, double dt_s);

  // Start over, the actuators at rest at `position` (e.g. the plant's initial command).
  void reset(const ActuatorVector& position);
  // One control step; returns the current fault set.
  const IdentifiedFaultSet& update(const IdentifierInput& input);

  // The step graph's two edges, the same for the identifier node and the in-process loop:
  // the run's first sample starts the actuators where their feedback says, else at the
  // first command (the plant's initial state is on no topic), and is not judged; every
  // later sample k is judged against the command the actuators followed up to it (k-1),
  // with the dynamic pressure from airspeed where valid, else from ground speed.
  void start(const sensing::SensorSample& first, const ActuatorVector& first_command);
  const IdentifiedFaultSet& update(const sensing::SensorSample& sample, const ActuatorVector& applied_command);
  // A detector's Alarm (pair raised with the onset of its statistic, or cleared), heard
  // before the update it is to count for. A raise also corroborates the faults named within
  // alarms.window_s before its onset.
  void on_alarm(const std::string& pair, bool raised, double onset_s);
  // Adopts the set a previous process had identified (after start(): a restart, see
  // identifier_state.hpp): its actuators enter the residual at their identified state and
  // are no candidates again; the revision moves on, so the set is reported again.
  void take_over(const IdentifiedFaultSet& faults);
  const IdentifiedFaultSet& faults() const { return faults_; }
  const IdentifierDiagnostics& diagnostics() const { return diagnostics_; }
  // The residual of the latest step of the path that ran (zero while both sleep).
  const Wrench& residual() const { return latest_residual_ != nullptr ? *latest_residual_ : kNoResidual; }

 private:
  // One residual path: its residual, trigger and fit, with its own configuration.
  struct ResidualPath {
    ResidualPath(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                 const ResidualConfig& config, const std::string& source_file, double dt_s);
    ResidualConfig config;
    WrenchResidual residual;
    ResidualTrigger trigger;
    SignatureFit fit;
    bool awake = false;
    bool fitting = false;
    double fit_start_s = 0.0;
    bool fit_by_alarm = false;      // the running fit was started by an alarm's raise
    bool further_held = false;      // ... named a second actuator the further-fault bar held back
    double hold_until_s = -1.0;
  };
  // A value the rotor-borne path reported, refitted from the residual (exponential sums).
  struct Follow {
    int actuator = -1;
    double until_s = 0.0;
    int samples = 0;
    Wrench baseline = Wrench::Zero();  // the trigger's, from before the onset
    TiltSums tilt;                     // stuck tilt
    double angle_rad = 0.0;            // ... its followed angle
    double start_rad = 0.0;            // ... where the follow began (the slew's direction)
    double rate_radps = 0.0;           // ... and how fast it moves (low-passed)
    double reference = 0.0;            // the followed value follow_settle_s of following ago
    double reference_seen_s = -1.0;    // ... at this much following (samples x dt)
    int arrived_samples = 0;           // stuck tilt arrived: fits averaged since (0: still slewing)
    double arrived_sum_rad = 0.0;
    double gg = 0.0, gy = 0.0;         // lost efficiency: y = e g
  };
  enum class Regime { kNone, kWingBorne, kRotorBorne };

  static bool finite(const IdentifierInput& input);
  void record(int actuator, FaultKind kind, double value, double confidence, double time_s, std::uint32_t evidence);
  Regime regime(const sensing::SensorSample& sample);
  void update_residual_path(const IdentifierInput& input, double time_s);
  void run_path(ResidualPath& path, const IdentifierInput& input, double time_s, std::uint32_t candidates);
  bool accepts(const ResidualPath& path, const FitDecision& decision, double elapsed_s) const;
  void follow(const ResidualPath& path, double time_s);
  bool still_moving(double value, double threshold);
  void sleep(ResidualPath& path);
  void sleep_residual_paths();
  void learn_wind(const sensing::SensorSample& sample);
  // A rotor below feedback.rotor_loss.min_expected_thrust_n (expected): its tilt moves nothing.
  bool rotor_idle(int rotor) const;
  std::uint32_t residual_candidates(const sensing::SensorSample& sample, bool rotor_borne) const;

  const vehicle::VehicleDescription& vehicle_;
  IdentificationConfig config_;
  vehicle::EffectivenessModel model_;
  double dt_s_;
  vehicle::ActuatorLagModel lag_;
  FeedbackMonitor feedback_;
  AlarmEvidence alarms_;
  ResidualPath wing_;
  ResidualPath hover_;
  TiltSignature tilts_;
  Follow follow_;
  // The mean horizontal wind of the airframe estimate's flow, learned wing-borne while the
  // residual is quiet (no fit, no hold): what a fit attributes is not learned away as wind.
  control::WindEstimate wind_;
  ActuatorVector state_ = ActuatorVector::Zero();  // expected physical state, faults included
  double altitude_down_m_ = 0.0;   // GNSS down position, low-passed
  bool altitude_seen_ = false;
  double ground_down_m_ = 0.0;     // of the latest rotor-idle sample
  bool ground_seen_ = false;
  const Wrench* latest_residual_ = nullptr;
  IdentifiedFaultSet faults_;
  IdentifierDiagnostics diagnostics_;
};

}  // namespace vtol::identification

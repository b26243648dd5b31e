// The fault identifier: fed once per control step with what the vehicle measures and the
// command the actuators were following, it names failed actuators, their kind and value,
// and keeps the current identified fault set (idl/fault.idl FaultReport's content).
//
//   command -> ActuatorLagModel -> expected actuator state
//   feedback (valid) vs expected          -> FeedbackMonitor   -> LOSS / LOCK, that actuator
//   measured wrench - explained wrench    -> ResidualTrigger  -> SignatureFit over the
//     (actuators without valid feedback,      candidates without feedback -> best hypothesis
//      wing-borne: airspeed >= min)
//
// Actuators with valid feedback enter the residual at their measured value, so their own
// failures do not disturb the residual path; an identified actuator enters at its
// identified state. Reports are latched (never withdrawn); a value is refreshed as the
// evidence settles (a servo still slewing to where it stuck, a rotor spinning down).
// The residual path only runs wing-borne: in hover the surfaces move no air, and a rotor or
// tilt without feedback is not identified there (docs/IDENTIFICATION.md). It does not use
// the detectors' alarms. Non-finite samples are rejected and counted, never used.
#pragma once

#include "vtol/identification/actuator_lag.hpp"
#include "vtol/identification/feedback_monitor.hpp"
#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/identification/residual_trigger.hpp"
#include "vtol/identification/signature_fit.hpp"
#include "vtol/identification/wrench_residual.hpp"

namespace vtol::identification {

// What the identifier is doing, for logs, traces and tests.
struct IdentifierDiagnostics {
  bool residual_active = false;     // wing-borne, residual window full
  double change_norm = 0.0;         // weighted norm of residual - baseline
  bool fitting = false;             // a trigger fired, hypotheses being fitted
  int triggers = 0;                 // how often the residual trigger fired
  int dropped_fits = 0;             // triggers no hypothesis explained
  FitDecision last_decision;        // of the latest finished fit
  std::uint64_t rejected_samples = 0;
};

class FaultIdentifier {
 public:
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
  const IdentifiedFaultSet& faults() const { return faults_; }
  const IdentifierDiagnostics& diagnostics() const { return diagnostics_; }
  // The residual of the latest step (zero while the residual path sleeps).
  const Wrench& residual() const { return residual_.residual(); }

 private:
  static bool finite(const IdentifierInput& input);
  void record(int actuator, FaultKind kind, double value, double confidence, double time_s, Evidence evidence);
  void update_residual_path(const IdentifierInput& input, double time_s);
  void sleep_residual_path();
  std::uint32_t residual_candidates(const sensing::SensorSample& sample) const;

  const vehicle::VehicleDescription& vehicle_;
  IdentificationConfig config_;
  vehicle::EffectivenessModel model_;
  double dt_s_;
  ActuatorLagModel lag_;
  FeedbackMonitor feedback_;
  WrenchResidual residual_;
  ResidualTrigger trigger_;
  SignatureFit fit_;
  ActuatorVector state_ = ActuatorVector::Zero();  // expected physical state, faults included
  bool residual_awake_ = false;
  double fit_start_s_ = 0.0;
  double hold_until_s_ = -1.0;
  IdentifiedFaultSet faults_;
  IdentifierDiagnostics diagnostics_;
};

}  // namespace vtol::identification

// Which actuator explains a change of the wrench residual, fitted by least squares over the
// samples after the trigger. Each hypothesis has one unknown; with b_k the actuator's column
// of the effectiveness matrix at sample k and u_k its expected (healthy) value:
//   lost rotor:    r_k = -a b_k u_k          a = 1 - efficiency
//   stuck servo:   r_k =  b_k (c - u_k)       c = stuck angle, i.e. y_k = r_k + b_k u_k = b_k c
// Weighted (W = diag of 1/scale^2 per axis) normal equations from running sums:
//   lock: c = sum b'Wy / sum b'Wb,   SSE = sum y'Wy - c sum b'Wy
//   loss: a = sum g'Wr / sum g'Wg,   g = -b u,   SSE = sum r'Wr - a sum g'Wr
// The best hypothesis has the smallest SSE; it is accepted when it explains at least
// min_explained_fraction of sum r'Wr, its confidence 1 - SSE_best / SSE_runner_up reaches
// min_confidence, and its value is physical (efficiency in [0, 1] within
// loss_efficiency_margin, a stuck angle within travel plus lock_range_margin_rad). A stuck surface that the command happens not to move
// is still identified (c comes from the offset itself); two actuators with parallel columns
// (the ailerons in roll) are told apart by the axes where their columns differ (heave
// force and pitch moment), which is why the force residual is part of the fit.
#pragma once

#include <array>

#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::identification {

struct FitDecision {
  bool accepted = false;
  int actuator = -1;
  FaultKind kind = FaultKind::kNone;
  double value = 0.0;
  double confidence = 0.0;
  double explained_fraction = 0.0;
  int runner_up = -1;   // actuator of the second-best hypothesis, -1 when none
};

class SignatureFit {
 public:
  SignatureFit(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config);

  // Start a new fit over the given candidates (bit i: actuator i may be the failed one).
  void start(std::uint32_t candidate_mask);
  // One sample: the residual change, the effectiveness matrix at the sample's state and the
  // expected healthy actuator values; weights 1/scale^2 per axis.
  void add(const Wrench& change, const vehicle::EffectivenessMatrix& matrix, const ActuatorVector& expected,
           const Eigen::Matrix<double, 6, 1>& weights);
  FitDecision decide() const;
  int samples() const { return samples_; }

 private:
  struct Sums {
    double bb = 0.0, by = 0.0, yy = 0.0;
  };
  std::array<vehicle::ActuatorKind, kActuatorCount> kinds_{};
  std::array<double, kActuatorCount> min_{};
  std::array<double, kActuatorCount> max_{};
  double min_explained_ = 0.0;
  double min_confidence_ = 0.0;
  double range_margin_rad_ = 0.0;
  double efficiency_margin_ = 0.0;
  std::uint32_t candidates_ = 0;
  std::array<Sums, kActuatorCount> sums_{};
  double rr_ = 0.0;
  int samples_ = 0;
};

}  // namespace vtol::identification

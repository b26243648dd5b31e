// Which actuator explains a change of the wrench residual, fitted by least squares over the
// samples after the trigger. Each hypothesis has one unknown; with b_k the actuator's column
// of the effectiveness matrix at sample k and u_k its expected (healthy) value, averaged over
// the residual's window as the residual is (WrenchResidual::window_state):
//   lost rotor:    r_k = -a b_k u_k          a = 1 - efficiency
//   stuck surface: r_k =  b_k (c - u_k)       c = stuck angle, i.e. y_k = r_k + b_k u_k = b_k c
//   stuck tilt:    r_k = T_k (g(c) - g(u_k))  exact, not linearised (a tilt stuck 45 deg from
//                  its command is far outside the Jacobian's reach): the rotor wrench per
//                  newton is linear in the thrust direction, g(t) = sin t A + cos t B
//                  (A = g(90 deg), B = g(0)), so y_k = r_k + T_k g(u_k) = T_k (A sin c + B cos c)
//                  and the SSE is a quadratic form in (sin c, cos c), minimised over c in travel
// Weighted (W = diag of 1/scale^2 per axis) normal equations from running sums:
//   lock: c = sum b'Wy / sum b'Wb,   SSE = sum y'Wy - c sum b'Wy
//   loss: a = sum g'Wr / sum g'Wg,   g = -b u,   SSE = sum r'Wr - a sum g'Wr
// The best hypothesis has the smallest SSE; it is accepted when it explains at least
// min_explained_fraction of sum r'Wr (its SSE taken at the reported value, clamped to
// travel or to [0, 1]), its confidence 1 - SSE_best / SSE_runner_up reaches
// min_confidence, and its value is physical (efficiency at least -loss_efficiency_margin and
// at most 1 + that margin, and where its spin-down ends at most max_loss_efficiency: a
// rotor that kept more is no loss, a stuck angle within travel plus lock_range_margin_rad). A stuck surface that the command happens not to move
// is still identified (c comes from the offset itself); two actuators with parallel columns
// (the ailerons in roll) are told apart by the axes where their columns differ (heave
// force and pitch moment), which is why the force residual is part of the fit.
//
// Unseen wind competes with the actuators (config `wind_hypotheses`): a gust along body y
// or z whose speed may ramp over the fit, r_k = d_k (w0 + w1 t_k) (d_k the residual's wind
// column at sample k, WrenchResidual::wind_columns; two unknowns, as a gust rises or falls
// through a 0.1 s fit). Such a change is no fault: when a wind hypothesis fits best the
// decision names nothing (wind_explained), and the best actuator's confidence is taken
// against the better of its runner-up and the best wind. A lateral gust and a rudder lock
// load the same fin; they part where the command moves the rudder and the gust does not
// follow it.
#pragma once

#include <array>

#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/identification/wrench_residual.hpp"
#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::identification {

// The weighted least-squares sums of one stuck-tilt hypothesis, y = T (A sin c + B cos c):
// with p = T A, q = T B, SSE(c) = yy - 2 (py sin c + qy cos c) + pp sin^2 c + 2 pq sin c cos c
// + qq cos^2 c.
struct TiltSums {
  double pp = 0.0, pq = 0.0, qq = 0.0, py = 0.0, qy = 0.0, yy = 0.0;
  void add(const Wrench& p, const Wrench& q, const Wrench& y, const Eigen::Matrix<double, 6, 1>& w, double weight = 1.0);
  void scale(double factor);
  double sse(double angle_rad) const;
  // The angle in [min_rad, max_rad] of least SSE (a 0.5 deg grid, then a parabola through
  // the best point and its neighbours).
  double best_angle(double min_rad, double max_rad) const;
};

// The constant vectors of each rotor's stuck-tilt signature: A = g(90 deg), B = g(0).
struct TiltSignature {
  explicit TiltSignature(const vehicle::VehicleDescription& vehicle);
  TiltSignature() = default;
  std::array<Wrench, vehicle::kRotorCount> along_x{};  // A
  std::array<Wrench, vehicle::kRotorCount> along_z{};  // B
  // p, q of rotor r at thrust T; y = change + T g(tilt) (the hypothesis' own variable).
  void terms(int rotor, double thrust_n, double tilt_rad, const Wrench& change, Wrench& p, Wrench& q, Wrench& y) const;
};

struct FitDecision {
  bool accepted = false;
  int actuator = -1;
  FaultKind kind = FaultKind::kNone;
  double value = 0.0;
  double confidence = 0.0;
  double explained_fraction = 0.0;
  int runner_up = -1;   // actuator of the second-best hypothesis, -1 when none
  bool wind_explained = false;  // an unseen wind change fits better than every actuator
};

class SignatureFit {
 public:
  // dt_s > 0: a lost rotor's efficiency accounts for its spin-down (latest_efficiency).
  SignatureFit(const vehicle::VehicleDescription& vehicle, const ResidualConfig& config, double dt_s = 0.0);
  SignatureFit(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config)
      : SignatureFit(vehicle, config.residual) {}

  // Start a new fit over the given candidates (bit i: actuator i may be the failed one).
  void start(std::uint32_t candidate_mask);
  // One sample: the residual change, the effectiveness matrix at the sample's state and the
  // expected healthy actuator values; weights 1/scale^2 per axis; the residual's wind
  // columns at the sample (used when the config's wind_hypotheses is on).
  void add(const Wrench& change, const vehicle::EffectivenessMatrix& matrix, const ActuatorVector& expected,
           const Eigen::Matrix<double, 6, 1>& weights, const WindColumns& wind = WindColumns::Zero());
  bool wind_hypotheses() const { return wind_hypotheses_; }
  FitDecision decide() const;
  int samples() const { return samples_; }
  // A rotor hypothesis' efficiency where its spin-down ends: a rotor still spinning down
  // during the fit window has lost more than the window's mean says. Its speed relative to
  // the healthy expectation, w = sqrt(1 - a) (a fitted per sample), approaches sqrt(e) as a
  // first-order lag with the spin-down time constant (decay d per step), so from the first
  // and the latest sample of the fit, j steps apart: sqrt(e) = (w_last - d^j w_first) /
  // (1 - d^j), at most the latest sample's own efficiency. 1 without a sample.
  double latest_efficiency(int actuator) const;

 private:
  struct Sums {
    double bb = 0.0, by = 0.0, yy = 0.0;
  };
  std::array<vehicle::ActuatorKind, kActuatorCount> kinds_{};
  std::array<int, kActuatorCount> component_{};
  std::array<double, kActuatorCount> min_{};
  std::array<double, kActuatorCount> max_{};
  double min_explained_ = 0.0;
  double min_confidence_ = 0.0;
  double range_margin_rad_ = 0.0;
  double efficiency_margin_ = 0.0;
  double max_loss_efficiency_ = 1.0;
  bool wind_hypotheses_ = false;
  std::uint32_t candidates_ = 0;
  std::array<Sums, kActuatorCount> sums_{};
  std::array<Sums, kActuatorCount> latest_{};  // a rotor's sums of the latest sample only
  std::array<Sums, kActuatorCount> first_{};   // ... of the fit's first sample
  std::array<double, kActuatorCount> spin_down_decay_{};  // per step, 0: no correction
  std::array<TiltSums, vehicle::kRotorCount> tilt_sums_{};
  // A gust's least-squares sums over the basis (1, t): its speed may ramp along the fit.
  struct WindSums {
    Eigen::Matrix2d dd = Eigen::Matrix2d::Zero();
    Eigen::Vector2d dr = Eigen::Vector2d::Zero();
  };
  std::array<WindSums, 2> wind_sums_{};  // body y, body z
  TiltSignature tilts_;
  double rr_ = 0.0;
  int samples_ = 0;
};

}  // namespace vtol::identification

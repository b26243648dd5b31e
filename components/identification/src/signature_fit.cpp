// Least-squares match of a residual change against each actuator's signature (see
// signature_fit.hpp).
#include "vtol/identification/signature_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtol::identification {

SignatureFit::SignatureFit(const vehicle::VehicleDescription& vehicle, const IdentificationConfig& config)
    : min_explained_(config.residual.min_explained_fraction),
      min_confidence_(config.residual.min_confidence),
      range_margin_rad_(config.residual.lock_range_margin_rad),
      efficiency_margin_(config.residual.loss_efficiency_margin) {
  for (int i = 0; i < kActuatorCount; ++i) {
    const vehicle::ActuatorInfo& a = vehicle.actuators.at(static_cast<std::size_t>(i));
    kinds_[static_cast<std::size_t>(i)] = a.kind;
    min_[static_cast<std::size_t>(i)] = a.min;
    max_[static_cast<std::size_t>(i)] = a.max;
  }
}

void SignatureFit::start(std::uint32_t candidate_mask) {
  candidates_ = candidate_mask;
  sums_.fill(Sums());
  rr_ = 0.0;
  samples_ = 0;
}

void SignatureFit::add(const Wrench& r, const vehicle::EffectivenessMatrix& matrix, const ActuatorVector& expected,
                       const Eigen::Matrix<double, 6, 1>& w) {
  rr_ += r.cwiseProduct(w).dot(r);
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!(candidates_ & (1u << i))) continue;
    Sums& s = sums_[static_cast<std::size_t>(i)];
    const Wrench b = matrix.col(i);
    if (kinds_[static_cast<std::size_t>(i)] == vehicle::ActuatorKind::kRotorThrust) {
      const Wrench g = -b * expected[i];
      s.bb += g.cwiseProduct(w).dot(g);
      s.by += g.cwiseProduct(w).dot(r);
    } else {
      const Wrench y = r + b * expected[i];
      s.bb += b.cwiseProduct(w).dot(b);
      s.by += b.cwiseProduct(w).dot(y);
      s.yy += y.cwiseProduct(w).dot(y);
    }
  }
  ++samples_;
}

FitDecision SignatureFit::decide() const {
  FitDecision d;
  if (samples_ == 0 || rr_ <= 0.0) return d;
  double best_sse = std::numeric_limits<double>::infinity(), second_sse = best_sse;
  double best_value = 0.0;
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!(candidates_ & (1u << i))) continue;
    const Sums& s = sums_[static_cast<std::size_t>(i)];
    if (s.bb <= 0.0) continue;  // no effect at all in this window: no signature
    const double coefficient = s.by / s.bb;
    const bool rotor = kinds_[static_cast<std::size_t>(i)] == vehicle::ActuatorKind::kRotorThrust;
    const double sse = std::max(0.0, (rotor ? rr_ : s.yy) - coefficient * s.by);
    double value = rotor ? 1.0 - coefficient : coefficient;
    bool physical = rotor ? (value >= -efficiency_margin_ && value <= 1.0 + efficiency_margin_)
                          : (value >= min_[static_cast<std::size_t>(i)] - range_margin_rad_ &&
                             value <= max_[static_cast<std::size_t>(i)] + range_margin_rad_);
    if (!physical) continue;
    value = rotor ? std::clamp(value, 0.0, 1.0)
                  : std::clamp(value, min_[static_cast<std::size_t>(i)], max_[static_cast<std::size_t>(i)]);
    if (sse < best_sse) {
      second_sse = best_sse;
      d.runner_up = d.actuator;
      best_sse = sse;
      best_value = value;
      d.actuator = i;
      d.kind = rotor ? FaultKind::kLoss : FaultKind::kLock;
    } else if (sse < second_sse) {
      second_sse = sse;
      d.runner_up = i;
    }
  }
  if (d.actuator < 0) return d;
  d.value = best_value;
  d.explained_fraction = 1.0 - best_sse / rr_;
  d.confidence = std::isfinite(second_sse) && second_sse > 0.0 ? 1.0 - best_sse / second_sse : 1.0;
  d.accepted = d.explained_fraction >= min_explained_ && d.confidence >= min_confidence_;
  return d;
}

}  // namespace vtol::identification

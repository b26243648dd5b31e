// Least-squares match of a residual change against each actuator's signature (see
// signature_fit.hpp).
#include "vtol/identification/signature_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace vtol::identification {

void TiltSums::add(const Wrench& p, const Wrench& q, const Wrench& y, const Eigen::Matrix<double, 6, 1>& w, double weight) {
  const Wrench wp = weight * p.cwiseProduct(w), wq = weight * q.cwiseProduct(w);
  pp += wp.dot(p);
  pq += wp.dot(q);
  qq += wq.dot(q);
  py += wp.dot(y);
  qy += wq.dot(y);
  yy += weight * y.cwiseProduct(w).dot(y);
}

void TiltSums::scale(double f) {
  pp *= f;
  pq *= f;
  qq *= f;
  py *= f;
  qy *= f;
  yy *= f;
}

double TiltSums::sse(double c) const {
  const double s = std::sin(c), k = std::cos(c);
  return yy - 2.0 * (py * s + qy * k) + pp * s * s + 2.0 * pq * s * k + qq * k * k;
}

double TiltSums::best_angle(double min_rad, double max_rad) const {
  constexpr double kStepRad = 0.5 * M_PI / 180.0;
  const int n = std::max(1, static_cast<int>(std::ceil((max_rad - min_rad) / kStepRad)));
  const double step = (max_rad - min_rad) / n;
  int best = 0;
  double best_sse = sse(min_rad);
  for (int i = 1; i <= n; ++i) {
    const double e = sse(min_rad + i * step);
    if (e < best_sse) {
      best_sse = e;
      best = i;
    }
  }
  if (best == 0 || best == n) return min_rad + best * step;
  const double lo = sse(min_rad + (best - 1) * step), hi = sse(min_rad + (best + 1) * step);
  const double curvature = lo - 2.0 * best_sse + hi;
  const double offset = curvature > 0.0 ? 0.5 * (lo - hi) / curvature : 0.0;
  return min_rad + (best + std::clamp(offset, -1.0, 1.0)) * step;
}

TiltSignature::TiltSignature(const vehicle::VehicleDescription& vehicle) {
  const vehicle::EffectivenessModel model(vehicle);
  for (int r = 0; r < vehicle::kRotorCount; ++r) {
    along_x[static_cast<std::size_t>(r)] = model.rotor_unit_wrench(r, 0.5 * M_PI);
    along_z[static_cast<std::size_t>(r)] = model.rotor_unit_wrench(r, 0.0);
  }
}

void TiltSignature::terms(int rotor, double thrust_n, double tilt_rad, const Wrench& change, Wrench& p, Wrench& q,
                          Wrench& y) const {
  p = thrust_n * along_x[static_cast<std::size_t>(rotor)];
  q = thrust_n * along_z[static_cast<std::size_t>(rotor)];
  y = change + std::sin(tilt_rad) * p + std::cos(tilt_rad) * q;
}

SignatureFit::SignatureFit(const vehicle::VehicleDescription& vehicle, const ResidualConfig& config, double dt_s)
    : min_explained_(config.min_explained_fraction),
      min_confidence_(config.min_confidence),
      range_margin_rad_(config.lock_range_margin_rad),
      efficiency_margin_(config.loss_efficiency_margin),
      max_loss_efficiency_(config.max_loss_efficiency),
      wind_hypotheses_(config.wind_hypotheses),
      tilts_(vehicle) {
  for (int i = 0; i < kActuatorCount; ++i) {
    const vehicle::ActuatorInfo& a = vehicle.actuators.at(static_cast<std::size_t>(i));
    kinds_[static_cast<std::size_t>(i)] = a.kind;
    component_[static_cast<std::size_t>(i)] = a.component;
    if (a.kind == vehicle::ActuatorKind::kRotorThrust && dt_s > 0.0) {
      spin_down_decay_[static_cast<std::size_t>(i)] =
          std::exp(-dt_s / vehicle.rotors.at(static_cast<std::size_t>(a.component)).time_constant_down_s);
    }
    min_[static_cast<std::size_t>(i)] = a.min;
    max_[static_cast<std::size_t>(i)] = a.max;
  }
}

void SignatureFit::start(std::uint32_t candidate_mask) {
  candidates_ = candidate_mask;
  sums_.fill(Sums());
  latest_.fill(Sums());
  first_.fill(Sums());
  tilt_sums_.fill(TiltSums());
  wind_sums_.fill(WindSums());
  rr_ = 0.0;
  samples_ = 0;
}

void SignatureFit::add(const Wrench& r, const vehicle::EffectivenessMatrix& matrix, const ActuatorVector& expected,
                       const Eigen::Matrix<double, 6, 1>& w, const WindColumns& wind) {
  rr_ += r.cwiseProduct(w).dot(r);
  if (wind_hypotheses_) {
    // The gust's speed changes along the fit: w0 + w1 t (t in units of 100 steps).
    const Eigen::Vector2d basis(1.0, 0.01 * samples_);
    for (int axis = 0; axis < 2; ++axis) {
      const Wrench d = wind.col(axis);
      WindSums& s = wind_sums_[static_cast<std::size_t>(axis)];
      s.dd += d.cwiseProduct(w).dot(d) * basis * basis.transpose();
      s.dr += d.cwiseProduct(w).dot(r) * basis;
    }
  }
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!(candidates_ & (1u << i))) continue;
    Sums& s = sums_[static_cast<std::size_t>(i)];
    const Wrench b = matrix.col(i);
    const vehicle::ActuatorKind kind = kinds_[static_cast<std::size_t>(i)];
    if (kind == vehicle::ActuatorKind::kTilt) {
      const int rotor = component_[static_cast<std::size_t>(i)];
      Wrench p, q, y;
      tilts_.terms(rotor, expected[rotor], expected[i], r, p, q, y);
      tilt_sums_[static_cast<std::size_t>(rotor)].add(p, q, y, w);
      s.bb += p.cwiseProduct(w).dot(p) + q.cwiseProduct(w).dot(q);  // any effect at all
    } else if (kind == vehicle::ActuatorKind::kRotorThrust) {
      const Wrench g = -b * expected[i];
      Sums& latest = latest_[static_cast<std::size_t>(i)];
      latest.bb = g.cwiseProduct(w).dot(g);
      latest.by = g.cwiseProduct(w).dot(r);
      if (samples_ == 0) first_[static_cast<std::size_t>(i)] = latest;
      s.bb += latest.bb;
      s.by += latest.by;
    } else {
      const Wrench y = r + b * expected[i];
      s.bb += b.cwiseProduct(w).dot(b);
      s.by += b.cwiseProduct(w).dot(y);
      s.yy += y.cwiseProduct(w).dot(y);
    }
  }
  ++samples_;
}

double SignatureFit::latest_efficiency(int actuator) const {
  const auto k = static_cast<std::size_t>(actuator);
  const auto efficiency = [](const Sums& s) { return s.bb > 0.0 ? std::clamp(1.0 - s.by / s.bb, 0.0, 1.0) : 1.0; };
  const double now = efficiency(latest_[k]);
  const double decay = std::pow(spin_down_decay_[k], samples_ - 1);
  if (samples_ < 2 || decay <= 0.0 || decay >= 1.0) return now;
  const double speed = (std::sqrt(now) - decay * std::sqrt(efficiency(first_[k]))) / (1.0 - decay);
  return std::clamp(speed * std::abs(speed), 0.0, now);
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
    const bool rotor = kinds_[static_cast<std::size_t>(i)] == vehicle::ActuatorKind::kRotorThrust;
    double value = 0.0, sse = 0.0;
    if (kinds_[static_cast<std::size_t>(i)] == vehicle::ActuatorKind::kTilt) {
      // Searched over travel plus the margin: a minimum on the edge of that range is no fit.
      const TiltSums& t = tilt_sums_[static_cast<std::size_t>(component_[static_cast<std::size_t>(i)])];
      const double lo = min_[static_cast<std::size_t>(i)] - range_margin_rad_, hi = max_[static_cast<std::size_t>(i)] + range_margin_rad_;
      value = t.best_angle(lo, hi);
      if (value <= lo || value >= hi) continue;
      value = std::clamp(value, min_[static_cast<std::size_t>(i)], max_[static_cast<std::size_t>(i)]);
      sse = std::max(0.0, t.sse(value));
    } else {
      const double coefficient = s.by / s.bb;
      value = rotor ? 1.0 - coefficient : coefficient;
      // A rotor keeping more than max_loss_efficiency where its spin-down ends is no loss.
      const bool physical = rotor ? (value >= -efficiency_margin_ && value <= 1.0 + efficiency_margin_ &&
                                     latest_efficiency(i) <= max_loss_efficiency_)
                                  : (value >= min_[static_cast<std::size_t>(i)] - range_margin_rad_ &&
                                     value <= max_[static_cast<std::size_t>(i)] + range_margin_rad_);
      if (!physical) continue;
      value = rotor ? std::clamp(value, 0.0, 1.0)
                    : std::clamp(value, min_[static_cast<std::size_t>(i)], max_[static_cast<std::size_t>(i)]);
      // The hypothesis is judged at the value it reports: a fit beyond travel, clamped to
      // its stop, explains only what the stop does (a healthy surface driven against its
      // stop, where the model falls short of the plant, would otherwise look stuck there).
      const double c = rotor ? 1.0 - value : value;
      sse = std::max(0.0, (rotor ? rr_ : s.yy) - 2.0 * c * s.by + c * c * s.bb);
    }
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
  // The best unseen wind: no fault, and a competitor of the best actuator.
  double wind_sse = std::numeric_limits<double>::infinity();
  for (const WindSums& s : wind_sums_) {
    if (!(s.dd(0, 0) > 0.0)) continue;
    // One sample fixes no trend: the constant gust alone.
    const double explained = samples_ < 2 ? s.dr(0) * s.dr(0) / s.dd(0, 0) : s.dr.dot(s.dd.ldlt().solve(s.dr));
    wind_sse = std::min(wind_sse, std::max(0.0, rr_ - explained));
  }
  if (wind_sse <= best_sse) {
    d.wind_explained = true;
    d.explained_fraction = 1.0 - wind_sse / rr_;
    return d;
  }
  second_sse = std::min(second_sse, wind_sse);
  d.value = best_value;
  d.explained_fraction = 1.0 - best_sse / rr_;
  d.confidence = std::isfinite(second_sse) && second_sse > 0.0 ? 1.0 - best_sse / second_sse : 1.0;
  d.accepted = d.explained_fraction >= min_explained_ && d.confidence >= min_confidence_;
  return d;
}

}  // namespace vtol::identification

#include "vtol/sim/wind.hpp"

#include <cmath>

namespace vtol::sim {

WindModel::WindModel(const WindConfig& config, std::uint64_t seed, double dt_s)
    : config_(config),
      decay_(std::exp(-dt_s / config.turbulence_time_constant_s)),
      drive_scale_(std::sqrt(1.0 - decay_ * decay_)),
      engine_(seed),
      normal_(0.0, 1.0) {
  // Start in the stationary distribution rather than at zero.
  for (int i = 0; i < 3; ++i) turbulence_[i] = config_.turbulence_std_mps[i] * normal_(engine_);
}

Eigen::Vector3d WindModel::step(double time_s) {
  for (int i = 0; i < 3; ++i) {
    turbulence_[i] = decay_ * turbulence_[i] + drive_scale_ * config_.turbulence_std_mps[i] * normal_(engine_);
  }
  Eigen::Vector3d wind = config_.mean_ned_mps + turbulence_;
  for (const DiscreteGust& g : config_.gusts) {
    const double tau = time_s - g.start_s;
    if (tau >= 0.0 && tau <= g.duration_s) wind += g.amplitude_ned_mps * 0.5 * (1.0 - std::cos(2.0 * M_PI * tau / g.duration_s));
  }
  return wind;
}

}  // namespace vtol::sim

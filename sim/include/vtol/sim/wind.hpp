// Wind at the vehicle: a constant mean, seeded turbulence (first-order Gauss-Markov per NED
// axis, the discrete form of a Dryden-like low-pass noise) and discrete 1-cosine gusts.
//
// Uniform over the airframe (no spatial gradient across the span); no altitude profile.
// Deterministic: the same configuration and seed give the same sequence.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace vtol::sim {

// A discrete gust: v(t) = amplitude (1 - cos(2 pi (t - start) / duration)) / 2 on
// [start, start + duration], zero elsewhere.
struct DiscreteGust {
  double start_s = 0.0;
  double duration_s = 1.0;
  Eigen::Vector3d amplitude_ned_mps = Eigen::Vector3d::Zero();
};

struct WindConfig {
  Eigen::Vector3d mean_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d turbulence_std_mps = Eigen::Vector3d::Zero();  // stationary standard deviation
  double turbulence_time_constant_s = 1.0;                       // correlation time
  std::vector<DiscreteGust> gusts;
};

class WindModel {
 public:
  WindModel(const WindConfig& config, std::uint64_t seed, double dt_s);

  // Advances the turbulence by one step and returns the wind at time `time_s`.
  Eigen::Vector3d step(double time_s);
  const Eigen::Vector3d& turbulence_ned_mps() const { return turbulence_; }

 private:
  WindConfig config_;
  double decay_;           // exp(-dt / T)
  double drive_scale_;     // sqrt(1 - decay^2): keeps the stationary std at turbulence_std
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
  Eigen::Vector3d turbulence_ = Eigen::Vector3d::Zero();
};

}  // namespace vtol::sim

// Attitude step responses of the quaternion attitude + rate loop on the ideal rigid body
// (moments applied directly), with the vehicle's inertia.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "closed_loop.hpp"
#include "vtol/control/attitude_controller.hpp"
#include "vtol/control/rotation.hpp"

namespace vtol::control::test {
namespace {

struct StepResponse {
  double overshoot_fraction = 0.0;
  double settling_time_s = 0.0;     // last time outside 2 % of the step
  double rise_time_s = 0.0;         // first time at 90 %
  double max_cross_axis_rad = 0.0;
};

StepResponse attitude_step(int axis, double step_rad, const AttitudeGains& gains) {
  const auto& vehicle = repository_vehicle();
  const double dt = repository_controller_config().dt_s;
  IdealPlant plant(vehicle, TestAeroModel{});
  plant.set_state(state_at({0, 0, -1e4}));  // far from the ground: only rotation matters
  AttitudeController controller(vehicle.inertia_kgm2);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  target(axis) = step_rad;
  const Eigen::Quaterniond setpoint = quaternion_from_euler_rpy(target);
  StepResponse r;
  for (double t = dt; t <= 4.0; t += dt) {
    const PlantState& s = plant.state();
    WrenchSetpoint w;
    w.moment_body_nm = controller.update(gains, s.attitude, s.rate_body_radps, setpoint, Eigen::Vector3d::Zero(), dt).moment_body_nm;
    plant.step(w, dt);
    const Eigen::Vector3d euler = euler_rpy_from_quaternion(plant.state().attitude);
    const double y = euler(axis) / step_rad;
    r.overshoot_fraction = std::max(r.overshoot_fraction, y - 1.0);
    if (std::abs(y - 1.0) > 0.02) r.settling_time_s = t;
    if (r.rise_time_s == 0.0 && y >= 0.9) r.rise_time_s = t;
    for (int other = 0; other < 3; ++other) {
      if (other != axis) r.max_cross_axis_rad = std::max(r.max_cross_axis_rad, std::abs(euler(other)));
    }
  }
  return r;
}

void report(const char* name, const StepResponse& r) {
  std::cout << name << ": rise (90 %) " << r.rise_time_s << " s, 2 % settling " << r.settling_time_s << " s, overshoot "
            << 100.0 * r.overshoot_fraction << " %, cross-axis " << r.max_cross_axis_rad << " rad\n";
}

TEST(AttitudeStep, RollAndPitchOf20DegreesSettleWithinASecondWithoutOvershoot) {
  for (int axis : {0, 1}) {
    const StepResponse r = attitude_step(axis, 0.35, repository_controller_config().attitude_multirotor);
    report(axis == 0 ? "roll 20 deg" : "pitch 20 deg", r);
    EXPECT_LT(r.overshoot_fraction, 0.10) << axis;
    EXPECT_LT(r.settling_time_s, 1.0) << axis;
    EXPECT_LT(r.max_cross_axis_rad, 0.01) << axis;
  }
}

TEST(AttitudeStep, YawOf45DegreesIsRateLimitedAndSettles) {
  const AttitudeGains gains = repository_controller_config().attitude_multirotor;
  const StepResponse r = attitude_step(2, M_PI / 4, gains);
  report("yaw 45 deg", r);
  EXPECT_LT(r.overshoot_fraction, 0.10);
  // The yaw rate is limited: the step cannot be faster than angle / max rate.
  EXPECT_GT(r.rise_time_s, 0.9 * (M_PI / 4) / gains.max_rate_radps.z());
  EXPECT_LT(r.settling_time_s, 2.5);
  EXPECT_LT(r.max_cross_axis_rad, 0.01);
}

TEST(AttitudeStep, FixedWingGainsRollStepSettles) {
  const StepResponse r = attitude_step(0, 0.5, repository_controller_config().attitude_fixed_wing);
  report("fixed-wing gains roll 29 deg", r);
  EXPECT_LT(r.overshoot_fraction, 0.10);
  EXPECT_LT(r.settling_time_s, 1.5);
}

TEST(AttitudeStep, ZeroErrorAtRestAsksForNoMoment) {
  AttitudeController controller(repository_vehicle().inertia_kgm2);
  const Eigen::Quaterniond q = quaternion_from_euler_rpy({0.1, -0.2, 2.0});
  const AttitudeCommand c = controller.update(repository_controller_config().attitude_multirotor, q,
                                              Eigen::Vector3d::Zero(), q, Eigen::Vector3d::Zero(), 0.004);
  EXPECT_LT(c.moment_body_nm.norm(), 1e-12);
  EXPECT_LT(c.rate_setpoint_body_radps.norm(), 1e-12);
}

}  // namespace
}  // namespace vtol::control::test

// The controller configuration: the repository file loads and is consistent with the
// vehicle; bad values are ConfigErrors naming the field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "closed_loop.hpp"
#include "vtol/common/errors.hpp"
#include "vtol/control/controller_config.hpp"

namespace vtol::control {
namespace {

std::string repository_text() {
  std::ifstream in(kDefaultControllerFile);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The repository config with one `key: value` line (first match after `section`)
// replaced, parsed; returns the error or fails the test.
ConfigError error_with(const std::string& section, const std::string& key, const std::string& value) {
  std::string text = repository_text();
  const std::size_t at_section = section.empty() ? 0 : text.find(section + ":");
  const std::size_t at_key = text.find(key + ":", at_section);
  EXPECT_NE(at_key, std::string::npos) << key;
  const std::size_t end = text.find('\n', at_key);
  text.replace(at_key, end - at_key, key + ": " + value);
  try {
    parse_controller_config(ConfigNode::parse(text, "tiltrotor.yaml"), test::repository_vehicle());
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << key << ": " << value;
  return ConfigError("", 0, "", "");
}

TEST(ControllerConfig, RepositoryFileLoadsWithItsDocumentedNumbers) {
  const ControllerConfig c = test::repository_controller_config();
  EXPECT_DOUBLE_EQ(c.dt_s, 0.004);
  EXPECT_EQ(c.source_file, kDefaultControllerFile);
  EXPECT_NEAR(c.transition.tilt_fixed_wing_rad, M_PI / 2, 1e-4);
  EXPECT_GT(c.multirotor.max_thrust_fraction * rotors_total_max_thrust_n(test::repository_vehicle()),
            1.2 * test::repository_vehicle().weight_n());
  // The thrust-vector tilt limit must not cut the acceleration limit the velocity loop uses.
  EXPECT_GT(c.multirotor.max_tilt_rad, std::atan(c.multirotor.max_horizontal_accel_mps2 / 9.81));
}

TEST(ControllerConfig, OutOfRangeAndInconsistentValuesNameTheField) {
  EXPECT_EQ(error_with("", "dt_s", "0.5").field(), "dt_s");
  EXPECT_EQ(error_with("multirotor", "max_tilt_rad", "1.5").field(), "multirotor.max_tilt_rad");
  EXPECT_EQ(error_with("multirotor", "min_thrust_fraction", "0.4").field(), "multirotor.min_thrust_fraction");
  EXPECT_EQ(error_with("attitude_multirotor", "rate_gain_per_s", "[20, 0, 10]").field(), "attitude_multirotor.rate_gain_per_s");
  // Beyond the rotors' tilt range (100 deg) in the vehicle description.
  const ConfigError tilt = error_with("transition", "tilt_fixed_wing_rad", "2.0");
  EXPECT_EQ(tilt.field(), "transition.tilt_fixed_wing_rad");
  EXPECT_NE(tilt.reason().find("tilt range"), std::string::npos);
  // The schedule must start below the vehicle's transition airspeed (14 m/s).
  EXPECT_EQ(error_with("transition", "tilt_schedule_start_airspeed_mps", "15").field(),
            "transition.tilt_schedule_start_airspeed_mps");
  EXPECT_EQ(error_with("fixed_wing", "energy_rate_gain", "1.5").field(), "fixed_wing.energy_rate_gain");
  EXPECT_EQ(error_with("transition", "hover_entry_blend_s", "-1").field(), "transition.hover_entry_blend_s");
  EXPECT_EQ(error_with("landing", "touchdown_vertical_speed_mps", "0.9").field(), "landing.touchdown_vertical_speed_mps");
  EXPECT_EQ(error_with("attitude_estimate", "time_constant_s", "-0.1").field(), "attitude_estimate.time_constant_s");
}

TEST(ControllerConfig, AMisspeltKeyIsAnErrorNotIgnored) {
  const ConfigError e = error_with("fixed_wing", "l1_damping", "0.75\n  l1_dampnig: 0.8");
  EXPECT_EQ(e.field(), "fixed_wing.l1_dampnig");
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos);
  EXPECT_GT(e.line(), 0);
}

}  // namespace
}  // namespace vtol::control

// The vehicle description reader: what it refuses, each with file, line and field.
#include <gtest/gtest.h>

#include <sstream>

#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::vehicle {
namespace {

// The repository's vehicle file with one rotor default replaced, as text again (so errors
// carry lines).
ConfigNode with_rotor_default(const std::string& key, double value) {
  YAML::Node root = YAML::Clone(ConfigNode::load_file(kDefaultVehicleFile).yaml());
  root["rotor_defaults"][key] = value;
  std::ostringstream text;
  text << root;
  return ConfigNode::parse(text.str(), "vehicle.yaml");
}

// Found by tests/fuzz/fuzz_vehicle_description: a finite, positive thrust coefficient and
// maximum speed whose product k * w^2 overflows gave an actuator with an infinite limit.
TEST(VehicleDescription, AMaximumThrustThatOverflowsIsAConfigErrorNamingTheField) {
  try {
    parse_vehicle(with_rotor_default("max_speed_radps", 1.0e200));
    FAIL() << "accepted a rotor with an infinite maximum thrust";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "vehicle.yaml");
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.field(), "rotor_defaults.max_speed_radps") << e.what();
    EXPECT_NE(e.reason().find("not finite"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_vehicle(with_rotor_default("max_speed_radps", 1500.0)));
}

}  // namespace
}  // namespace vtol::vehicle

// Mission parsing: a valid mission with defaults and options, and every kind of bad
// mission rejected with a ConfigError naming the field.
#include <gtest/gtest.h>

#include <string>

#include "vtol/common/errors.hpp"
#include "vtol/control/mission.hpp"

namespace vtol::control {
namespace {

Mission parse(const std::string& text) { return parse_mission(ConfigNode::parse(text, "scenario.yaml")["mission"]); }

// The ConfigError of parsing `text`; fails the test when there is none.
ConfigError parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError("", 0, "", "");
}

TEST(MissionParse, ReadsActionsPositionsDefaultsAndOptions) {
  const Mission m = parse(R"(
scenario_name: x
mission:
  acceptance_radius_m: 1.5
  cruise_acceptance_radius_m: 25
  waypoints:
    - {action: takeoff, position_ned_m: [0, 0, -20]}
    - {action: hover, position_ned_m: [20, 0, -20], hold_s: 2, speed_mps: 3, yaw_rad: 1.0}
    - {action: transition, position_ned_m: [200, 0, -20], airspeed_mps: 17}
    - {action: cruise, position_ned_m: [400, 0, -30], acceptance_radius_m: 30}
    - {action: cruise, position_ned_m: [400, 300, -30]}
    - {action: back_transition, position_ned_m: [0, 300, -30]}
    - {action: land, position_ned_m: [10, 300, 0]}
)");
  ASSERT_EQ(m.waypoints.size(), 7u);
  EXPECT_TRUE(m.starts_on_ground());
  EXPECT_EQ(m.waypoints[0].action, WaypointAction::kTakeoff);
  EXPECT_EQ(m.waypoints[0].position_ned_m, Eigen::Vector3d(0, 0, -20));
  EXPECT_DOUBLE_EQ(m.waypoints[0].acceptance_radius_m, 1.5);
  EXPECT_DOUBLE_EQ(m.waypoints[1].hold_s, 2.0);
  EXPECT_DOUBLE_EQ(*m.waypoints[1].speed_mps, 3.0);
  EXPECT_DOUBLE_EQ(*m.waypoints[1].yaw_rad, 1.0);
  EXPECT_FALSE(m.waypoints[0].yaw_rad.has_value());
  EXPECT_DOUBLE_EQ(*m.waypoints[2].airspeed_mps, 17.0);
  EXPECT_DOUBLE_EQ(m.waypoints[3].acceptance_radius_m, 30.0);
  EXPECT_DOUBLE_EQ(m.waypoints[4].acceptance_radius_m, 25.0);  // cruise default
  EXPECT_EQ(m.waypoints[5].action, WaypointAction::kBackTransition);
  EXPECT_EQ(m.waypoints[6].action, WaypointAction::kLand);
}

TEST(MissionParse, AirStartsInEitherRegimeAreAllowed) {
  EXPECT_FALSE(parse("mission: {acceptance_radius_m: 1, cruise_acceptance_radius_m: 20, waypoints: "
                     "[{action: cruise, position_ned_m: [100, 0, -30]}]}")
                   .starts_on_ground());
  EXPECT_EQ(parse("mission: {acceptance_radius_m: 1, cruise_acceptance_radius_m: 20, waypoints: "
                  "[{action: hover, position_ned_m: [0, 0, -10]}, {action: land, position_ned_m: [0, 0, 0]}]}")
                .waypoints.size(),
            2u);
}

struct BadMission {
  const char* what;
  const char* waypoints;
  const char* field;   // expected in the error's field path
  const char* reason;  // expected in the error's reason
};

class MissionParseRejects : public ::testing::TestWithParam<BadMission> {};

TEST_P(MissionParseRejects, WithAFieldAndReason) {
  const BadMission& b = GetParam();
  const ConfigError e = parse_error(std::string("mission:\n  acceptance_radius_m: 1\n  cruise_acceptance_radius_m: 20\n  waypoints:\n") +
                                    b.waypoints);
  EXPECT_NE(e.field().find(b.field), std::string::npos) << b.what << ": field '" << e.field() << "'";
  EXPECT_NE(e.reason().find(b.reason), std::string::npos) << b.what << ": reason '" << e.reason() << "'";
  EXPECT_GT(e.line(), 0) << b.what;
  EXPECT_EQ(e.file(), "scenario.yaml");
}

INSTANTIATE_TEST_SUITE_P(
    Mission, MissionParseRejects,
    ::testing::Values(
        BadMission{"unknown action", "    - {action: loiter, position_ned_m: [0, 0, -10]}\n", "waypoints[0].action", "unknown action"},
        BadMission{"missing position", "    - {action: hover}\n", "waypoints[0].position_ned_m", "missing"},
        BadMission{"two numbers", "    - {action: hover, position_ned_m: [0, 0]}\n", "waypoints[0].position_ned_m", "3 numbers"},
        BadMission{"negative radius", "    - {action: hover, position_ned_m: [0, 0, -10], acceptance_radius_m: -1}\n",
                   "waypoints[0].acceptance_radius_m", "> 0"},
        BadMission{"misspelt key", "    - {action: hover, position_ned_m: [0, 0, -10], hold: 3}\n", "waypoints[0].hold",
                   "unknown key"},
        BadMission{"cruise without transition",
                   "    - {action: takeoff, position_ned_m: [0, 0, -10]}\n    - {action: cruise, position_ned_m: [100, 0, -10]}\n",
                   "waypoints[1].action", "wing-borne"},
        BadMission{"land from wing-borne flight",
                   "    - {action: cruise, position_ned_m: [100, 0, -10]}\n    - {action: land, position_ned_m: [200, 0, 0]}\n",
                   "waypoints[1].action", "rotor-borne"},
        BadMission{"takeoff not first",
                   "    - {action: hover, position_ned_m: [0, 0, -10]}\n    - {action: takeoff, position_ned_m: [0, 0, -20]}\n",
                   "waypoints[1].action", "first"},
        BadMission{"land not last",
                   "    - {action: hover, position_ned_m: [0, 0, -10]}\n    - {action: land, position_ned_m: [0, 0, 0]}\n"
                   "    - {action: hover, position_ned_m: [0, 0, -10]}\n",
                   "waypoints[1].action", "last"},
        BadMission{"transition last",
                   "    - {action: hover, position_ned_m: [0, 0, -10]}\n    - {action: transition, position_ned_m: [100, 0, -10]}\n",
                   "waypoints[1].action", "followed by a cruise"},
        BadMission{"transition without direction",
                   "    - {action: hover, position_ned_m: [0, 0, -10]}\n    - {action: transition, position_ned_m: [0, 0.5, -10]}\n"
                   "    - {action: cruise, position_ned_m: [100, 0, -10]}\n",
                   "waypoints[1].position_ned_m", "direction"},
        BadMission{"empty list", "    []\n", "waypoints", "non-empty"}));

TEST(MissionParse, MissingDefaultsAreReported) {
  const ConfigError e = [] {
    try {
      parse("mission:\n  waypoints: [{action: hover, position_ned_m: [0, 0, -10]}]\n");
    } catch (const ConfigError& err) {
      return err;
    }
    return ConfigError("", 0, "", "");
  }();
  EXPECT_EQ(e.field(), "mission.acceptance_radius_m");
}

}  // namespace
}  // namespace vtol::control

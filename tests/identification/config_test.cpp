// The identification configuration: the repository's file loads with the numbers it
// states, and every bad field is a ConfigError naming that field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "support.hpp"
#include "vtol/testing/config_text.hpp"

namespace vtol::identification::test {
namespace {

std::string error_of(const std::string& text) {
  return vtol::testing::config_error_of([&] { parse_identification_config(ConfigNode::parse(text, "ident.yaml")); });
}

// The repository's file with one line replaced.
std::string repository_text_with(const std::string& from, const std::string& to) {
  std::ifstream in(kDefaultIdentificationFile);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return vtol::testing::with_replaced(buffer.str(), from, to);
}

TEST(IdentificationConfig, RepositoryFileLoads) {
  const IdentificationConfig& c = repository_config();
  EXPECT_EQ(c.source_file, kDefaultIdentificationFile);
  EXPECT_GT(c.rotor_loss.max_thrust_ratio, c.rotor_loss.lost_below_ratio);
  EXPECT_GE(c.residual.max_fit_window_s, c.residual.fit_window_s);
  EXPECT_GT(c.residual.force_scale_n.minCoeff(), 0.0);
}

TEST(IdentificationConfig, BadFieldsNameTheField) {
  EXPECT_NE(error_of(repository_text_with("max_thrust_ratio: 0.75", "max_thrust_ratio: 1.5")).find("feedback.rotor_loss.max_thrust_ratio"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("persistence_s: 0.06", "persistence_s: -1")).find("feedback.servo_lock.persistence_s"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("max_fit_window_s: 1.0", "max_fit_window_s: 0.01")).find("residual.max_fit_window_s"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("min_confidence: 0.2", "min_confidnce: 0.2")).find("min_confidnce"), std::string::npos);
  EXPECT_NE(error_of(repository_text_with("force_scale_n: [0.3, 0.3, 3.0]", "force_scale_n: [0.3, 0.0, 3.0]")).find("residual.force_scale_n"),
            std::string::npos);
  EXPECT_NE(error_of("feedback: {}\nresidual: {}\n").find("rotor_loss"), std::string::npos);
  EXPECT_NE(error_of(repository_text_with("wind_time_constant_s: 30.0", "wind_time_constant_s: -1.0")).find("residual.wind_time_constant_s"),
            std::string::npos);
}

TEST(IdentificationConfig, TheAlarmsBlockIsChecked) {
  EXPECT_TRUE(repository_config().alarms.enabled);
  EXPECT_NE(error_of(repository_text_with("  enabled: true", "  enabled: maybe")).find("alarms.enabled"), std::string::npos);
  EXPECT_NE(error_of(repository_text_with("  window_s: 1.0 ", "  window_s: -1.0 ")).find("alarms.window_s"), std::string::npos);
  EXPECT_NE(error_of(repository_text_with("  start_fraction: 0.5", "  start_fraction: 1.5")).find("alarms.start_fraction"), std::string::npos);
  EXPECT_NE(error_of(repository_text_with("  start_fraction: 0.5", "  start_fractoin: 0.5")).find("start_fractoin"), std::string::npos);
}

TEST(IdentificationConfig, TheFurtherFaultBarIsNoLowerThanTheFirst) {
  const ResidualConfig& r = repository_config().residual;
  EXPECT_GE(r.further_fault.fit_window_s, r.fit_window_s);
  EXPECT_GE(r.further_fault.min_confidence, r.min_confidence);
  EXPECT_NE(error_of(repository_text_with("    fit_window_s: 0.3 ", "    fit_window_s: 2.0 ")).find("residual.further_fault.fit_window_s"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("    min_confidence: 0.8 ", "    min_confidence: 0.1 ")).find("residual.further_fault.min_confidence"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("  further_fault:", "  further_falt:")).find("further_falt"), std::string::npos);
}

TEST(IdentificationConfig, HoverBlockIsCheckedLikeTheWingBorneOne) {
  const IdentificationConfig& c = repository_config();
  EXPECT_LT(c.hover.max_ground_speed_mps, c.residual.min_airspeed_mps) << "the two paths never overlap";
  EXPECT_EQ(c.hover_residual.aero_fade_full_mps, c.residual.aero_fade_full_mps);
  EXPECT_NE(error_of(repository_text_with("max_ground_speed_mps: 5.0", "max_ground_speed_mps: 15.0")).find("hover_residual.max_ground_speed_mps"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("max_fit_window_s: 0.5", "max_fit_window_s: 0.001")).find("hover_residual.max_fit_window_s"),
            std::string::npos);
  EXPECT_NE(error_of(repository_text_with("hover_residual:", "hover_residual:\n  min_airspeed_mps: 3.0")).find("min_airspeed_mps"),
            std::string::npos) << "the wing-borne path's own keys are not the hover path's";
  IdentificationConfig long_window = c;
  long_window.hover_residual.window_s = 1.0;
  try {
    FaultIdentifier(tiltrotor(), long_window, kDtS);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hover_residual.window_s"), std::string::npos) << e.what();
  }
}

TEST(IdentificationConfig, WindowLongerThanTheRingIsRejected) {
  IdentificationConfig c = repository_config();
  c.residual.window_s = 1.0;  // 250 steps > WrenchResidual::kMaxWindowSteps
  EXPECT_THROW(FaultIdentifier(tiltrotor(), c, kDtS), ConfigError);
}

}  // namespace
}  // namespace vtol::identification::test

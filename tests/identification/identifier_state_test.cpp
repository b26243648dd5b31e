// What a restarted identifier takes over (identifier_state.hpp): the kept file reads back
// exactly what was written, every bad field is a ConfigError naming it, and an adopted set
// is reported again once, not a second time when the same failure is seen again.
#include <gtest/gtest.h>

#include <string>

#include "support.hpp"
#include "vtol/common/fault_evidence.hpp"
#include "vtol/identification/identifier_state.hpp"
#include "vtol/testing/config_text.hpp"

namespace vtol::identification::test {
namespace {

IdentifierState two_faults() {
  IdentifierState s;
  s.time_s = 10.004;
  s.report_id = 3;
  s.faults.faults[0] = {tiltrotor().actuator_index("rotor_front_right"), FaultKind::kLoss, 0.0, 0.86, 5.016,
                        kEvidenceWrenchResidual | kEvidenceDetectorAlarm};
  s.faults.faults[1] = {tiltrotor().actuator_index("elevator"), FaultKind::kLock, 0.1049999999, 0.41, 7.3, kEvidenceFeedback};
  s.faults.count = 2;
  return s;
}

IdentifierState read_back(const std::string& yaml) {
  return parse_identifier_state(ConfigNode::parse(yaml, "identifier_faults.yaml"), tiltrotor());
}

std::string error_of(const std::string& yaml) {
  return vtol::testing::config_error_of([&] { read_back(yaml); });
}

TEST(IdentifierState, WhatIsWrittenReadsBackExactly) {
  const IdentifierState s = two_faults();
  const IdentifierState r = read_back(to_yaml(s, tiltrotor()));
  EXPECT_EQ(r.time_s, s.time_s);
  EXPECT_EQ(r.report_id, s.report_id);
  ASSERT_EQ(r.faults.count, 2);
  for (int i = 0; i < 2; ++i) {
    const IdentifiedFault& a = s.faults.faults[static_cast<std::size_t>(i)];
    const IdentifiedFault& b = r.faults.faults[static_cast<std::size_t>(i)];
    EXPECT_EQ(b.actuator, a.actuator);
    EXPECT_EQ(b.kind, a.kind);
    EXPECT_EQ(b.value, a.value);
    EXPECT_EQ(b.confidence, a.confidence);
    EXPECT_EQ(b.detected_time_s, a.detected_time_s);
    EXPECT_EQ(b.evidence, a.evidence);
  }
}

TEST(IdentifierState, NoFaultReadsBackAsNone) {
  IdentifierState s;
  s.time_s = 0.004;
  const IdentifierState r = read_back(to_yaml(s, tiltrotor()));
  EXPECT_EQ(r.faults.count, 0);
  EXPECT_EQ(r.report_id, 0u);
  EXPECT_EQ(r.time_s, 0.004);
}

TEST(IdentifierState, EveryBadFieldIsAConfigErrorNamingIt) {
  const std::string good = to_yaml(two_faults(), tiltrotor());
  auto with = [&](const std::string& from, const std::string& to) { return vtol::testing::with_replaced(good, from, to); };
  EXPECT_NE(error_of(with("rotor_front_right", "rotor_middle")).find("faults[0].actuator"), std::string::npos);
  EXPECT_NE(error_of(with("kind: lock", "kind: stuck")).find("faults[1].kind"), std::string::npos);
  EXPECT_NE(error_of(with("value: 0,", "value: 1.5,")).find("faults[0].value"), std::string::npos);
  EXPECT_NE(error_of(with("evidence: feedback", "evidence: feedback+hunch")).find("faults[1].evidence"), std::string::npos);
  EXPECT_NE(error_of(with("elevator", "rotor_front_right")).find("faults[1].actuator"), std::string::npos);
  EXPECT_NE(error_of(with("report_id: 3", "report_id: -1")).find("report_id"), std::string::npos);
  EXPECT_NE(error_of(good + "hypotheses: []\n").find("hypotheses"), std::string::npos);
  EXPECT_NE(error_of("time_s: 1\nreport_id: 0\nfaults: {}\n").find("faults"), std::string::npos);
}

TEST(IdentifierState, EvidenceTextReadsBackToItsBits) {
  for (std::uint32_t bits = 0; bits < 16; ++bits) {
    std::uint32_t back = 0xffu;
    ASSERT_TRUE(evidence_from_text(evidence_text(bits), back)) << evidence_text(bits);
    EXPECT_EQ(back, bits) << evidence_text(bits);
  }
  std::uint32_t bits = 0;
  EXPECT_FALSE(evidence_from_text("feedback+", bits));
  EXPECT_FALSE(evidence_from_text("", bits));
}

TEST(FaultIdentifier, ATakenOverSetIsReportedAgainOnceAndNotNamedTwice) {
  FaultIdentifier identifier(tiltrotor(), repository_config(), kDtS);
  const ActuatorVector hover = hover_command();
  identifier.start(hover_sample(0.0, hover), hover);
  const unsigned before = identifier.faults().revision;
  IdentifiedFaultSet taken;
  const int rotor = tiltrotor().thrust_index(1);
  taken.faults[0] = {rotor, FaultKind::kLoss, 0.0, 0.9, 5.0, kEvidenceFeedback};
  taken.count = 1;
  identifier.take_over(taken);
  ASSERT_EQ(identifier.faults().count, 1);
  EXPECT_EQ(identifier.faults().faults[0].actuator, rotor);
  EXPECT_GT(identifier.faults().revision, before) << "a taken-over set must be reported again";
  // The same rotor's feedback then shows it stopped while commanded: already in the set,
  // it is not named again (no new revision, no second entry).
  const unsigned adopted = identifier.faults().revision;
  ActuatorVector feedback = hover;
  feedback[rotor] = 0.0;
  FaultIdentifier fresh(tiltrotor(), repository_config(), kDtS);  // the control: names it
  fresh.start(hover_sample(0.0, hover), hover);
  for (int k = 1; k <= 250; ++k) {
    identifier.update(hover_sample(k * kDtS, feedback), hover);
    fresh.update(hover_sample(k * kDtS, feedback), hover);
  }
  ASSERT_NE(fresh.faults().find(rotor), nullptr) << "the feedback never showed the stopped rotor";
  EXPECT_EQ(identifier.faults().count, 1);
  EXPECT_EQ(identifier.faults().revision, adopted);
}

}  // namespace
}  // namespace vtol::identification::test

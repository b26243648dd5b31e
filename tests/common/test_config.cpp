// ConfigNode and QosCatalog: errors name file, line and field; profiles become the QoS asked.
#include <gtest/gtest.h>

#include <fstream>

#include "vtol/common/config.hpp"
#include "vtol/common/qos.hpp"

using vtol::ConfigError;
using vtol::ConfigNode;
using vtol::bus::QosCatalog;

namespace {
std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Config, MissingFileNamesThePath) {
  const std::string msg = error_of([] { ConfigNode::load_file("/nonexistent/dir/qos.yaml"); });
  EXPECT_NE(msg.find("/nonexistent/dir/qos.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(Config, SyntaxErrorNamesTheLine) {
  const std::string msg = error_of([] { ConfigNode::parse("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml"); });
  EXPECT_NE(msg.find("broken.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax"), std::string::npos) << msg;
}

TEST(Config, WrongTypeNamesFieldAndLine) {
  const ConfigNode n = ConfigNode::parse("vehicle:\n  mass_kg: heavy\n", "v.yaml");
  try {
    n["vehicle"].get_double("mass_kg");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "v.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "vehicle.mass_kg");
    EXPECT_NE(std::string(e.what()).find("expected a number, got 'heavy'"), std::string::npos) << e.what();
  }
}

TEST(Config, MissingFieldAndRangeAreNamed) {
  const ConfigNode n = ConfigNode::parse("rotors:\n  - {name: a, thrust: -1}\n", "r.yaml");
  EXPECT_NE(error_of([&] { n["rotors"].at(0).get_double("position"); }).find("rotors[0].position"), std::string::npos);
  const std::string range = error_of([&] { n["rotors"].at(0).get_positive("thrust"); });
  EXPECT_NE(range.find("rotors[0].thrust"), std::string::npos) << range;
  EXPECT_NE(range.find("must be > 0"), std::string::npos) << range;
}

// Found by tests/fuzz/fuzz_config_yaml: a list as a key escaped keys() as a yaml-cpp
// bad-conversion exception, which names neither the file nor the field.
TEST(Config, AKeyThatIsNotANameIsAConfigErrorWithFileLineAndField) {
  const ConfigNode root = ConfigNode::parse("mission:\n  name: a\n  ? [x, y]\n  : 1\n", "mission.yaml");
  const std::string msg = error_of([&] { root["mission"].keys(); });
  EXPECT_NE(msg.find("mission.yaml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("field 'mission'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("plain name"), std::string::npos) << msg;
  EXPECT_EQ(ConfigNode::parse("{a: 1, 2: b}").keys(), (std::vector<std::string>{"a", "2"}));
}

TEST(Qos, UnknownProfileOfATopicIsAnError) {
  const ConfigNode n = ConfigNode::parse(
      "profiles:\n  p: {reliability: reliable}\ntopics:\n  T: {type: SimStep, profile: q}\n", "qos.yaml");
  const std::string msg = error_of([&] { QosCatalog::parse(n); });
  EXPECT_NE(msg.find("topics.T.profile"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown QoS profile 'q'"), std::string::npos) << msg;
}

TEST(Qos, UnknownSettingAndBadValueAreErrors) {
  EXPECT_NE(error_of([] { QosCatalog::parse(ConfigNode::parse("profiles:\n  p: {relability: reliable}\ntopics: {}\n", "q.yaml")); })
                .find("profiles.p.relability"),
            std::string::npos);
  EXPECT_NE(error_of([] { QosCatalog::parse(ConfigNode::parse("profiles:\n  p: {history: keep_some}\ntopics: {}\n", "q.yaml")); })
                .find("must be 'keep_last' or 'keep_all'"),
            std::string::npos);
  EXPECT_NE(error_of([] { QosCatalog::parse(ConfigNode::parse("profiles:\n  p: {depth: many}\ntopics: {}\n", "q.yaml")); })
                .find("expected an integer"),
            std::string::npos);
}

TEST(Qos, ProfileBecomesTheRequestedDdsQos) {
  const QosCatalog c = QosCatalog::parse(ConfigNode::parse(
      "profiles:\n  cmd: {reliability: reliable, history: keep_last, depth: 3, durability: transient_local,"
      " deadline_ms: 50, liveliness_lease_ms: 300}\ntopics:\n  ActuatorCommand: {type: ActuatorCommand, profile: cmd}\n",
      "qos.yaml"));
  const auto qos = vtol::bus::make_qos(c.profile("cmd"));
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &rel, &blocking));
  EXPECT_EQ(rel, DDS_RELIABILITY_RELIABLE);
  dds_history_kind_t hist;
  int32_t depth;
  ASSERT_TRUE(dds_qget_history(qos.get(), &hist, &depth));
  EXPECT_EQ(hist, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 3);
  dds_durability_kind_t dur;
  ASSERT_TRUE(dds_qget_durability(qos.get(), &dur));
  EXPECT_EQ(dur, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_duration_t deadline;
  ASSERT_TRUE(dds_qget_deadline(qos.get(), &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(50));
  dds_liveliness_kind_t live;
  dds_duration_t lease;
  ASSERT_TRUE(dds_qget_liveliness(qos.get(), &live, &lease));
  EXPECT_EQ(lease, DDS_MSECS(300));
}

TEST(Qos, ProjectCatalogLoadsAndCoversEveryIdlTopic) {
  const QosCatalog c = QosCatalog::load("config/qos.yaml");
  for (const char* t : {"VehicleState", "ActuatorState", "SensorData", "SignalFrame", "ControlSetpoint", "WrenchSetpoint",
                        "ActuatorCommand", "PairResidual", "Alarm", "FaultReport", "AllocationStatus", "FaultInjection",
                        "SimStep", "StepAck", "ComponentStatus"}) {
    EXPECT_NO_THROW(c.topic(t)) << t;
  }
  EXPECT_TRUE(c.profile(c.topic("FaultReport").profile).transient_local);
  EXPECT_GT(c.profile(c.topic("ActuatorCommand").profile).deadline_s, 0.0);
}

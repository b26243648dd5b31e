// The restart policy of deploy/run.sh's supervisor (config/deploy/supervision.yaml) and its
// partition map (deploy/hil/*.yaml).
#include <gtest/gtest.h>

#include "vtol/supervision/partition.hpp"
#include "vtol/supervision/restart_policy.hpp"

namespace vtol::supervision {
namespace {

std::string policy_without(const std::string& left_out, const std::string& allocator = "{restart: on-failure, max_restarts: 2, backoff_s: 0.5}") {
  std::string text = "components:\n";
  for (const std::string& c : supervised_components()) {
    if (c == left_out) continue;
    text += "  " + c + ": " + (c == "allocator" ? allocator : std::string("{restart: never}")) + "\n";
  }
  return text;
}

TEST(RestartPolicy, TheRepositoryPolicyRestartsTheControlPathAndNeverTheJudgeOrThePlant) {
  const auto policies = load_restart_policies(VTOL_SOURCE_DIR "/config/deploy/supervision.yaml");
  ASSERT_EQ(policies.size(), supervised_components().size());
  for (const RestartPolicy& p : policies) {
    const bool restarted = p.component == "sensing" || p.component == "controller" || p.component == "allocator" ||
                           p.component == "identifier" || p.component == "detector";
    EXPECT_EQ(p.restart, restarted ? Restart::kOnFailure : Restart::kNever) << p.component;
    if (restarted) {
      EXPECT_GE(p.max_restarts, 1) << p.component;
    }
  }
  for (const RestartPolicy& p : load_restart_policies(VTOL_SOURCE_DIR "/config/deploy/no_restarts.yaml")) {
    EXPECT_EQ(p.restart, Restart::kNever) << p.component;
  }
}

TEST(RestartPolicy, TheBackOffDoublesForEachRestart) {
  const auto policies = parse_restart_policies(ConfigNode::parse(policy_without(""), "s.yaml"));
  const RestartPolicy& allocator = policies[5];
  ASSERT_EQ(allocator.component, "allocator");
  EXPECT_EQ(allocator.max_restarts, 2);
  EXPECT_DOUBLE_EQ(backoff_before_restart_s(allocator, 1), 0.5);
  EXPECT_DOUBLE_EQ(backoff_before_restart_s(allocator, 3), 2.0);
}

// PARSE of TEXT (read as FILE) must throw a ConfigError naming FILE and saying WHAT.
template <typename Parse>
void expect_config_error(Parse parse, const std::string& text, const std::string& file, const std::string& what) {
  try {
    parse(ConfigNode::parse(text, file));
    FAIL() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

void expect_error_naming(const std::string& text, const std::string& field) {
  expect_config_error(parse_restart_policies, text, "supervision.yaml", field);
}

TEST(RestartPolicy, AComponentLeftOutOrAWrongRestartIsAConfigErrorNamingTheField) {
  expect_error_naming(policy_without("allocator"), "allocator");
  expect_error_naming(policy_without("", "{restart: always, max_restarts: 2, backoff_s: 0.5}"), "restart");
  expect_error_naming(policy_without("", "{restart: on-failure, backoff_s: 0.5}"), "max_restarts");
  expect_error_naming(policy_without("", "{restart: never, max_restarts: 2}"), "restart");
  expect_error_naming(policy_without("") + "  planner: {restart: never}\n", "planner");
}

}  // namespace
}  // namespace vtol::supervision

// The partition map of deploy/run.sh --partition (deploy/hil/two_hosts.yaml).
namespace vtol::supervision {
namespace {

void expect_partition_error(const std::string& text, const std::string& what) {
  expect_config_error(parse_partition, text, "p.yaml", what);
}

TEST(PartitionMap, TheRepositoryMapPutsEveryComponentOnExactlyOneHost) {
  const auto hosts = load_partition(VTOL_SOURCE_DIR "/deploy/hil/two_hosts.yaml");
  ASSERT_EQ(hosts.size(), 2u);
  EXPECT_EQ(hosts[0].name, "sim");
  EXPECT_EQ(hosts[0].address, "10.77.0.1");
  EXPECT_EQ(hosts[0].components, (std::vector<std::string>{"plant", "sensing", "scenario", "recorder"}));
  EXPECT_EQ(hosts[1].components, (std::vector<std::string>{"controller", "allocator", "detector", "identifier"}));
}

TEST(PartitionMap, AComponentOnNoHostABadAddressOrAnUnknownNameIsAnErrorNamingTheField) {
  const std::string all = "[plant, sensing, scenario, recorder, controller, allocator, detector]";
  expect_partition_error("hosts:\n  a: {address: 10.0.0.1, components: " + all + "}\n", "no host runs 'identifier'");
  expect_partition_error("hosts:\n  a: {address: 10.0.0.256, components: [plant]}\n", "hosts.a.address");
  expect_partition_error("hosts:\n  a: {address: 10.0.0.1, components: [planet]}\n", "unknown component 'planet'");
  expect_partition_error("hosts:\n  a: {address: 10.0.0.1, components: [plant]}\n  b: {address: 10.0.0.1, components: [sensing]}\n",
                         "host a's address too");
}

}  // namespace
}  // namespace vtol::supervision

// Hardware-in-the-loop partitioning: two network namespaces stand in for the simulation
// host and the flight computer of deploy/hil/two_hosts.yaml, each process using the
// unicast Cyclone configuration generated for its host. Samples must cross the link.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>

#include "vtol/testing/child_process.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;

class HilPartition : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "network namespaces need root; run as root to test HIL partitioning";
    if (std::system("command -v ip >/dev/null 2>&1") != 0) GTEST_SKIP() << "iproute2 (ip) is not installed";
    domain_ = vtol::testing::isolate_dds_domain();
    prefix_ = "vh" + std::to_string(getpid() % 100000);
    ASSERT_EQ(run("deploy/hil/netns_hosts.sh up " + kMap + " " + prefix_), 0);
    up_ = true;
    for (const char* host : {"sim", "flight"}) {
      const std::string file = ::testing::TempDir() + "/cyclone-" + prefix_ + "-" + host + ".xml";
      ASSERT_EQ(run("deploy/hil/make_cyclone_config.sh " + kMap + " " + std::string(host) + " > " + file), 0);
      config_[host] = file;
    }
  }
  void TearDown() override {
    if (up_) run("deploy/hil/netns_hosts.sh down " + kMap + " " + prefix_);
  }
  // The scripts read the map with this build's vtol-partition.
  static int run(const std::string& cmd) { return std::system(("VTOL_BIN=" VTOL_BIN_DIR " " + cmd).c_str()); }
  const std::string kMap = "deploy/hil/two_hosts.yaml";

  // argv that runs a project binary on one of the two hosts.
  std::vector<std::string> on_host(const std::string& host, std::vector<std::string> args) {
    std::vector<std::string> argv = {"/usr/sbin/ip", "netns", "exec", prefix_ + "-" + host, "/usr/bin/env",
                                     "CYCLONEDDS_URI=file://" + config_[host], "VTOL_DOMAIN_ID=" + std::to_string(domain_)};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  }

  int domain_ = 0;
  std::string prefix_;
  bool up_ = false;
  std::map<std::string, std::string> config_;
};

TEST_F(HilPartition, CommandsCrossFromFlightComputerToSimulationHost) {
  ChildProcess sub(on_host("sim", {bin_path("vtol-bus-peer"), "subscribe", "ActuatorCommand", "--count", "30", "--timeout", "20"}));
  ASSERT_TRUE(sub.wait_for_line("ready", 15s));
  ChildProcess pub(on_host("flight", {bin_path("vtol-bus-peer"), "publish", "ActuatorCommand", "--count", "30", "--rate",
                                      "100", "--wait-readers", "1"}));
  EXPECT_EQ(pub.wait(30s), 0);
  const auto done = sub.wait_for_line("done", 25s);
  ASSERT_TRUE(done);
  // Commands are keep-last: the last one must cross (exit 0); a slow reader may skip others.
  EXPECT_EQ(sub.wait(5s), 0);
  EXPECT_GT(std::stoi(done->substr(5)), 0);
}

TEST_F(HilPartition, FaultHistoryReachesALateJoinerOnTheOtherHost) {
  ChildProcess pub(on_host("sim", {bin_path("vtol-bus-peer"), "publish", "FaultReport", "--count", "3", "--rate", "100", "--hold"}));
  ASSERT_TRUE(pub.wait_for_line("published 3", 15s));
  ChildProcess sub(on_host("flight", {bin_path("vtol-bus-peer"), "subscribe", "FaultReport", "--count", "3", "--timeout", "20"}));
  const auto done = sub.wait_for_line("done", 25s);
  ASSERT_TRUE(done);
  EXPECT_EQ(*done, "done 3");
}

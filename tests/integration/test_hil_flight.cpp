// A whole flight across two hosts (deploy/run.sh --partition deploy/hil/two_hosts.yaml): the
// simulation host (plant, sensing, scenario, recorder) and the flight computer (controller,
// allocator, detectors, identifier) are two network namespaces joined by a point-to-point
// link, every sample between them crossing it by unicast. hover_motor_loss, identified, must
// pass as on one host, each component must really run in its host's namespace, and nothing
// (process or namespace) may be left afterwards. In lockstep: deterministic, the same bounds
// as on one host however loaded the machine. Not realtime, nor over a lossy, delayed link:
// realtime the flight fails on one host too on a loaded 2-core machine, and at 20 ms each
// way the control loop diverges (docs/DEPLOYMENT.md, "Across two hosts", measured).
//
// Needs root (namespaces); skipped only when not root. A bad partition map needs no root.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <regex>

#include "main_job_support.hpp"

using vtol::testing::json_value;
using vtol::testing::read_file;

namespace {

// Where each executable of a run belongs in deploy/hil/two_hosts.yaml (vtol-topic is the recorder).
const std::map<std::string, std::string> kHostOf = {
    {"vtol-plant", "sim"},          {"vtol-sensing", "sim"},      {"vtol-scenario", "sim"},      {"vtol-topic", "sim"},
    {"vtol-controller", "flight"},  {"vtol-allocator", "flight"}, {"vtol-detector", "flight"}, {"vtol-identifier", "flight"}};

std::string netns_of_pid(int pid) {
  char link[64] = {};
  const std::string path = "/proc/" + std::to_string(pid) + "/ns/net";
  const ssize_t n = readlink(path.c_str(), link, sizeof(link) - 1);
  return n > 0 ? std::string(link, static_cast<std::size_t>(n)) : "";
}

// The "net:[INODE]" a process in namespace NAME (made by `ip netns add`) links to.
std::string netns_named(const std::string& name) {
  struct stat s {};
  if (stat(("/run/netns/" + name).c_str(), &s) != 0) return "";
  return "net:[" + std::to_string(s.st_ino) + "]";
}

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof(buf), p)) out += buf;
    pclose(p);
  }
  return out;
}

class HilFlight : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "network namespaces need root; run as root to fly across two hosts";
  }

  // Flies hover_motor_loss identified across the partition (EXTRA: more run.sh flags); at
  // t = 10 s checks which namespace every component runs in. Returns the summary.
  std::string fly_partitioned(const std::vector<std::string>& extra) {
    std::vector<std::string> args{"--partition", "deploy/hil/two_hosts.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::map<std::string, std::string> netns;  // host -> namespace name, as run.sh announces it
    const std::regex announced(R"(^run\.sh: host (\w+) \([0-9.]+\) is netns (\S+),)");
    bool checked = false;
    rc_ = vtol::testing::run_main_job("hover_motor_loss", "identified", run_.out, args,
                                      [&](const std::string& line, vtol::testing::ChildProcess&) {
                                        std::smatch m;
                                        if (std::regex_search(line, m, announced)) netns[m[1]] = m[2];
                                        if (!checked && line.rfind("t   10.0 s", 0) == 0) {
                                          checked = true;
                                          expect_each_component_in_its_namespace(netns);
                                        }
                                      });
    EXPECT_TRUE(checked) << "the flight never reached t = 10 s";
    EXPECT_EQ(netns.size(), 2u) << "run.sh did not announce both hosts";
    for (const auto& [host, name] : netns) {
      EXPECT_EQ(command_output("ip netns list").find(name), std::string::npos) << "namespace " << name << " left behind";
    }
    EXPECT_TRUE(vtol::testing::pids_on_my_domain("").empty()) << "a process of the run is still running";
    return read_file(run_.out + "/hover_motor_loss/identified/summary.json");
  }

  void expect_each_component_in_its_namespace(const std::map<std::string, std::string>& netns) {
    for (const auto& [binary, host] : kHostOf) {
      ASSERT_TRUE(netns.count(host)) << "run.sh did not say which namespace host " << host << " is";
      const std::string expected = netns_named(netns.at(host));
      ASSERT_FALSE(expected.empty()) << "no namespace " << netns.at(host);
      const std::vector<int> pids = vtol::testing::pids_on_my_domain(binary);
      EXPECT_FALSE(pids.empty()) << binary << " is not running at t = 10 s";
      for (int pid : pids) EXPECT_EQ(netns_of_pid(pid), expected) << binary << " (pid " << pid << ") is not on host " << host;
    }
  }

  void expect_passed(const std::string& summary) {
    EXPECT_EQ(rc_, 0);
    ASSERT_FALSE(summary.empty()) << "no summary.json where a one-host run puts it";
    EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
    EXPECT_GT(std::stod(json_value(summary, "duration_s")), 29.0) << "judged to the plant's end: " << summary;
    EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
  }

  vtol::testing::MainJobRun run_{"hil_flight"};
  int rc_ = -1;
};

TEST_F(HilFlight, InLockstepHoverMotorLossIdentifiedPassesAcrossTwoHosts) {
  const std::string summary = fly_partitioned({});
  expect_passed(summary);
  // The recording is where a one-host run puts it, and it heard the flight computer's commands.
  const auto commands = vtol::testing::recorded_commands(run_.out + "/hover_motor_loss/identified/recording/ActuatorCommand.csv");
  EXPECT_GT(commands.size(), 1000u) << "the simulation host's recorder heard few ActuatorCommands";
}

// A bad map is refused before anything starts: one line naming file, field and reason, exit 2.
TEST(HilPartitionMap, ABadMapIsOneClearErrorAndExitTwo) {
  vtol::testing::MainJobRun run("hil_bad_map");
  const std::string map = ::testing::TempDir() + "/bad_map_" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream f(map);
    f << "hosts:\n  sim:\n    address: 10.77.0.1\n    components: [plant, sensing, scenario, recorder, allocator]\n"
         "  flight:\n    address: 10.77.0.2\n    components: [controller, allocator, detector, identifier]\n";
  }
  const std::string bin_dir = VTOL_BIN_DIR;
  const std::string out = command_output("BUILD_DIR=" + bin_dir.substr(0, bin_dir.rfind('/')) +
                                         " bash deploy/run.sh hover_motor_loss --realtime --partition " + map + " --out " +
                                         run.out + " 2>&1; echo rc=$?");
  EXPECT_NE(out.find("rc=2"), std::string::npos) << out;
  EXPECT_NE(out.find(map + ":7: field 'hosts.flight.components': 'allocator' is already on host sim"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(run.out + "/hover_motor_loss")) << "a run started on a bad map";
  std::remove(map.c_str());
}

}  // namespace

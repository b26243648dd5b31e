// vtol-plant + vtol-sensing + this test as the commander, in lockstep over real DDS:
// two identical runs recorded by `vtol-topic record --until-final-step` give byte-identical
// VehicleState and SensorData files, however the processes were scheduled.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "plant_process_support.hpp"
#include "vtol/common/endpoint.hpp"

namespace vtol::sim::test {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

long line_count(const std::string& text) { return static_cast<long>(std::count(text.begin(), text.end(), '\n')); }

class PlantSensingLockstep : public PlantProcessTest {
 protected:
  // Waits until the recorder's readers of these topics exist, so it misses no step.
  template <typename T>
  bool recorder_listens(const std::string& topic) {
    bus::Writer<T> probe(*participant, topic);
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (std::chrono::steady_clock::now() < deadline) {
      if (probe.matched_readers() >= 1) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

  // One recorded run of gusty hover (seeded turbulence) for 1 s of simulated time.
  void run_once(const std::string& out) {
    std::filesystem::remove_all(out);
    ChildProcess recorder(
        {bin_path("vtol-topic"), "record", "--out", out, "--until-final-step", "VehicleState", "SensorData", "SimStep"});
    ASSERT_TRUE(recorder_listens<vtol_msg_VehicleState>("VehicleState"));
    ASSERT_TRUE(recorder_listens<vtol_msg_SensorData>("SensorData"));
    ASSERT_TRUE(recorder_listens<vtol_msg_SimStep>("SimStep"));

    testing::LockstepCommander commander(*participant, "commander", false);
    auto sensing = start_logged("vtol-sensing", {"--config", "config/sensing/sensors.yaml"});
    ASSERT_TRUE(read_until(*sensing, "ready", 15s));
    auto plant = start_logged("vtol-plant", {"--scenario", "config/sim/gusty_hover.yaml", "--lockstep", "sensing,commander", "--duration", "1",
                                              // sensing, this test and the recorder
                                              "--wait-readers", "3"});
    ASSERT_TRUE(read_until(*plant, "ready", 15s));
    ASSERT_TRUE(commander.wait_for_plant(10.0));
    const std::vector<double> trim = hover_trim_command();
    EXPECT_EQ(fly(commander, [&](std::uint64_t) { return trim; }), 251);
    std::vector<std::string> plant_log;
    while (auto line = plant->read_line(10s)) plant_log.push_back(*line);
    EXPECT_EQ(plant->wait(10s), 0);
    for (const auto& l : plant_log) EXPECT_EQ(l.find("re-sending"), std::string::npos) << l;
    while (sensing->read_line(10s)) {
    }
    EXPECT_EQ(sensing->wait(10s), 0) << "sensing exits on the final step";
    EXPECT_EQ(recorder.wait(15s), 0);
  }
};

TEST_F(PlantSensingLockstep, TwoIdenticalRunsRecordByteIdenticalStreams) {
  const std::string base = ::testing::TempDir() + "/vtol_lockstep_" + std::to_string(getpid());
  run_once(base + "/a");
  if (HasFatalFailure()) return;
  run_once(base + "/b");
  if (HasFatalFailure()) return;
  for (const std::string topic : {"VehicleState", "SensorData"}) {
    const std::string a = file_text(base + "/a/" + topic + ".csv");
    const std::string b = file_text(base + "/b/" + topic + ".csv");
    // A header and one row per step 0..250: nothing lost, nothing repeated.
    EXPECT_EQ(line_count(a), 252) << topic;
    EXPECT_EQ(line_count(b), 252) << topic;
    EXPECT_TRUE(a == b) << topic << " differs between two identical runs";
  }
  // The streams are not trivially equal: the turbulence moved the vehicle and sensing added noise.
  const std::string sensors = file_text(base + "/a/SensorData.csv");
  std::istringstream rows(sensors);
  std::string header, first, row, last;
  std::getline(rows, header);
  std::getline(rows, first);
  while (std::getline(rows, row)) last = row;
  EXPECT_NE(first.substr(first.find(',', first.find(',') + 1)), last.substr(last.find(',', last.find(',') + 1)));
  std::filesystem::remove_all(base);
}

// The example component of docs/ARCHITECTURE.md ("Write a new component") in the lockstep
// loop: the plant waits for its acknowledgement at every step, so the run completes only if
// it answers each one; its last ComponentStatus counts them.
TEST_F(PlantSensingLockstep, TheExampleComponentRunsInTheLoop) {
  bus::Reader<vtol_msg_ComponentStatus> status(*participant, "ComponentStatus");
  testing::LockstepCommander commander(*participant, "commander", false);
  auto sensing = start_logged("vtol-sensing", {"--config", "config/sensing/sensors.yaml"});
  ASSERT_TRUE(read_until(*sensing, "ready", 15s));
  auto monitor = start_logged("vtol-attitude-monitor", {"--limit-deg", "20"});
  ASSERT_TRUE(read_until(*monitor, "ready", 15s));
  auto plant = start_logged("vtol-plant", {"--scenario", "config/sim/gusty_hover.yaml", "--lockstep",
                                            "sensing,attitude_monitor,commander", "--duration", "1", "--wait-readers", "2"});
  ASSERT_TRUE(read_until(*plant, "ready", 15s));
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  const std::vector<double> trim = hover_trim_command();
  EXPECT_EQ(fly(commander, [&](std::uint64_t) { return trim; }), 251);
  while (plant->read_line(10s)) {
  }
  EXPECT_EQ(plant->wait(10s), 0);
  while (monitor->read_line(10s)) {
  }
  EXPECT_EQ(monitor->wait(10s), 0) << "the example exits after the final step";
  std::string last;
  status.take_each([&](const vtol_msg_ComponentStatus& s) {
    if (std::string(s.component) == "attitude_monitor") last = s.message;
  });
  EXPECT_EQ(last, "251 steps, 0 outside") << "a level hover stays within 20 deg";
  while (sensing->read_line(10s)) {
  }
  EXPECT_EQ(sensing->wait(10s), 0);
}

}  // namespace
}  // namespace vtol::sim::test

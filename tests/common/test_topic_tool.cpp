// vtol-topic against samples another process publishes: record writes them as CSV with a
// units header; echo shows them readably; list discovers them; bad use exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vtol/testing/child_process.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;

class TopicTool : public ::testing::Test {
 protected:
  void SetUp() override { vtol::testing::isolate_dds_domain(); }
};

TEST_F(TopicTool, RecordWritesTheSamplesAnotherProcessPublished) {
  const std::string out = ::testing::TempDir() + "/vtol_record_" + std::to_string(getpid());
  std::filesystem::remove_all(out);
  ChildProcess rec({bin_path("vtol-topic"), "record", "--out", out, "--duration", "8", "ActuatorCommand", "FaultReport"});
  ChildProcess pub({bin_path("vtol-bus-peer"), "publish", "ActuatorCommand", "--count", "25", "--rate", "100",
                    "--wait-readers", "1"});
  ASSERT_EQ(pub.wait(20s), 0);
  ASSERT_EQ(rec.wait(20s), 0);

  std::ifstream csv(out + "/ActuatorCommand.csv");
  ASSERT_TRUE(csv) << "no CSV written";
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("header.step,header.stamp_ns [ns],header.source,count,command[0]", 0), 0u) << header;
  std::vector<long> steps;
  for (std::string line; std::getline(csv, line);) steps.push_back(std::stol(line.substr(0, line.find(','))));
  std::vector<long> expected(25);
  for (int i = 0; i < 25; ++i) expected[i] = i;
  // The recorder keeps all history: every published sample, in order.
  EXPECT_EQ(steps, expected);
  // A topic nobody published still gets its header, and no rows.
  std::ifstream empty(out + "/FaultReport.csv");
  std::string empty_header, row;
  std::getline(empty, empty_header);
  EXPECT_NE(empty_header.find("faults[0].kind"), std::string::npos);
  EXPECT_FALSE(std::getline(empty, row));
}

TEST_F(TopicTool, EchoShowsSamplesOfAnotherProcess) {
  ChildProcess pub({bin_path("vtol-bus-peer"), "publish", "ActuatorCommand", "--count", "0", "--rate", "50",
                    "--wait-readers", "1"});
  ChildProcess echo({bin_path("vtol-topic"), "echo", "ActuatorCommand", "--count", "2", "--timeout", "15"});
  EXPECT_TRUE(echo.wait_for_line("header.source: bus-peer", 15s));
  EXPECT_TRUE(echo.wait_for_line("command[11]: 0", 5s));
  EXPECT_EQ(echo.wait(15s), 0);
}

TEST_F(TopicTool, ListDiscoversAnotherProcessTopic) {
  ChildProcess pub({bin_path("vtol-bus-peer"), "publish", "VehicleState", "--count", "0", "--rate", "20"});
  ChildProcess list({bin_path("vtol-topic"), "list", "--wait", "2"});
  const auto line = list.wait_for_line("VehicleState", 15s);
  ASSERT_TRUE(line);
  EXPECT_NE(line->find("vtol::msg::VehicleState"), std::string::npos) << *line;
  EXPECT_EQ(list.wait(10s), 0);
}

TEST_F(TopicTool, BadUseExitsTwoWithOneLine) {
  ChildProcess unknown_topic({bin_path("vtol-topic"), "echo", "NoSuchTopic", "--count", "1"});
  EXPECT_EQ(unknown_topic.wait(10s), 2);
  ChildProcess bad_flag({bin_path("vtol-topic"), "hz", "SimStep", "--windw", "1"});
  EXPECT_EQ(bad_flag.wait(10s), 2);
  ChildProcess missing_qos({bin_path("vtol-topic"), "list", "--qos", "/nonexistent/qos.yaml"});
  EXPECT_EQ(missing_qos.wait(10s), 2);
}

// The main job end to end: deploy/run.sh starts every component as its own process over DDS
// in lockstep, records every topic and judges the flight. A motor lost in hover is survived
// when the allocator is told (the paper's known-failure case) and not when it is unaware,
// and when the identifier process names it from what the vehicle measures (the scenario
// then tells nothing); paced on the wall clock the stack keeps flying; two lockstep runs of
// the same scenario record identical streams; --sensors reaches every process; an allocator
// killed in a realtime flight and not restarted (no-restarts policy) leaves the judge to the
// plant's end, crash included.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "main_job_support.hpp"

using namespace std::chrono_literals;
using vtol::testing::json_value;
using vtol::testing::read_file;

namespace {

class MainJob : public ::testing::Test {
 protected:
  // Runs the main job; returns its exit code.
  int run(const std::string& scenario, const std::string& knowledge, const std::string& out,
          const std::vector<std::string>& extra = {}) {
    return vtol::testing::run_main_job(scenario, knowledge, out, extra);
  }
  vtol::testing::MainJobRun run_{"vtol_main_job"};
  const std::string& out_ = run_.out;
};

}  // namespace

TEST_F(MainJob, MotorLostInHoverIsSurvivedOnlyWhenTheAllocatorKnows) {
  // The unaware run is the comparison: its crash is no failure of the job.
  EXPECT_EQ(run("hover_motor_loss", "both", out_), 0);
  const std::string known = read_file(out_ + "/hover_motor_loss/known/summary.json");
  const std::string unaware = read_file(out_ + "/hover_motor_loss/unaware/summary.json");
  ASSERT_FALSE(known.empty()) << "no summary for the known run";
  ASSERT_FALSE(unaware.empty()) << "no summary for the unaware run";
  EXPECT_EQ(json_value(known, "crashed"), "false") << known;
  EXPECT_LT(std::stod(json_value(known, "altitude_loss_m")), 2.0) << known;
  // Unaware, the allocator keeps commanding the dead motor: the vehicle goes down.
  const bool crashed = json_value(unaware, "crashed") == "true";
  const double loss = std::stod(json_value(unaware, "altitude_loss_m"));
  EXPECT_TRUE(crashed || loss > 5.0) << unaware;
  // Every topic was recorded, and the figures were drawn.
  EXPECT_TRUE(std::filesystem::exists(out_ + "/hover_motor_loss/known/recording/ActuatorCommand.csv"));
  EXPECT_TRUE(std::filesystem::exists(out_ + "/hover_motor_loss/known/recording/FaultReport.csv"));
}

TEST_F(MainJob, MotorLostInHoverIsSurvivedWhenTheIdentifierNamesIt) {
  // Nobody tells the allocator: vtol-identifier names the motor from its ESC telemetry.
  EXPECT_EQ(run("hover_motor_loss", "identified", out_), 0);
  const std::string dir = out_ + "/hover_motor_loss/identified";
  const std::string summary = read_file(dir + "/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary for the identified run";
  EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
  EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
  // What the pipeline did is in the summary: named right, nothing else named, and a
  // detector pair alarmed soon after the 5 s onset, none before it.
  EXPECT_EQ(json_value(summary, "identified_correctly"), "true") << summary;
  EXPECT_EQ(json_value(summary, "false_reports"), "0") << summary;
  EXPECT_EQ(json_value(summary, "false_alarms"), "0") << summary;
  ASSERT_NE(json_value(summary, "first_alarm_s"), "null") << summary;
  EXPECT_LT(std::stod(json_value(summary, "first_alarm_s")), 7.0) << summary;
  // Every FaultReport is the identifier's and names the front-right motor, lost: first from
  // its ESC feedback soon after 5 s, then the same set once a detector pair's alarm
  // corroborates it (evidence bits: feedback 1, detector alarm 4).
  std::istringstream reports(read_file(dir + "/recording/FaultReport.csv"));
  std::string line;
  std::getline(reports, line);  // column names
  const auto columns = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string c; std::getline(in, c, ',');) out.push_back(c);
    return out;
  };
  const std::vector<std::string> names = columns(line);
  const auto evidence_at = std::find(names.begin(), names.end(), "faults[0].evidence") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(evidence_at), names.size()) << line;
  std::vector<std::pair<long long, std::string>> rows;  // step, evidence
  while (std::getline(reports, line)) {
    EXPECT_NE(line.find(",identifier,"), std::string::npos) << line;
    EXPECT_NE(line.find(",1,0,FAULT_LOSS,0,"), std::string::npos) << line;  // count 1, actuator 0, LOSS 0
    const std::vector<std::string> c = columns(line);
    ASSERT_GT(c.size(), static_cast<std::size_t>(evidence_at)) << line;
    rows.emplace_back(std::stoll(c[0]), c[static_cast<std::size_t>(evidence_at)]);
  }
  ASSERT_EQ(rows.size(), 2u) << "the report, then its corroboration";
  EXPECT_GE(rows[0].first, 1250);  // onset at 5 s = step 1250
  EXPECT_LE(rows[0].first, 1265);
  EXPECT_EQ(rows[0].second, "1");
  EXPECT_GT(rows[1].first, rows[0].first);
  EXPECT_LE(rows[1].first, 1250 + 500) << "a pair alarms within 2 s of the onset";
  EXPECT_EQ(rows[1].second, "5");
}

TEST_F(MainJob, PacedOnTheWallClockTheStackKeepsFlying) {
  // Realtime: the plant does not wait, samples may be skipped, and no component may wait for
  // a step that will not come (the controller's saturation feedback once stalled the stack
  // here after 13 s; the vehicle fell).
  EXPECT_EQ(run("hover_nominal", "known", out_, {"--realtime"}), 0);
  const std::string summary = read_file(out_ + "/hover_nominal/nominal/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary for the realtime run";
  EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
  EXPECT_GT(std::stod(json_value(summary, "duration_s")), 29.0) << "the judge stopped hearing the stack: " << summary;
  EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
}

using vtol::testing::kill_on_my_domain;

TEST_F(MainJob, AnAllocatorKilledInFlightIsJudgedToThePlantsEnd) {
  // Realtime: the allocator is killed 12 s in; nothing restarts it (the no-restarts policy),
  // the plant holds the last command, then cuts the rotors (config/sim/plant.yaml's
  // command_loss) and the hover is lost. The summary must say so: judged to the plant's final
  // step, the crash in it, not stopped when the commands did.
  std::thread killer([] {
    std::this_thread::sleep_for(14s);  // ~2 s of start-up and discovery, then 12 s of flight
    EXPECT_EQ(kill_on_my_domain("vtol-allocator"), 1);
  });
  run("hover_motor_loss", "known", out_, {"--realtime", "--supervision", "config/deploy/no_restarts.yaml"});
  killer.join();
  const std::string summary = read_file(out_ + "/hover_motor_loss/known/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(json_value(summary, "crashed"), "true") << "the plant saw a crash the summary misses: " << summary;
  EXPECT_EQ(json_value(summary, "passed"), "false") << summary;
  // Judged to the plant's final step, which came after the commands stopped, the 1 s hold,
  // the failsafe and the fall (the plant's log says when each was).
  const std::string plant_log = read_file(out_ + "/hover_motor_loss/known/logs/plant.log");
  std::smatch failsafe, end;
  ASSERT_TRUE(std::regex_search(plant_log, failsafe, std::regex(R"(\(([0-9.]+) s\): commands lost for [0-9.]+ s: failsafe stop_rotors)")))
      << plant_log;
  ASSERT_TRUE(std::regex_search(plant_log, end, std::regex(R"(final step [0-9]+ at ([0-9.]+) s)"))) << plant_log;
  EXPECT_GT(std::stod(end[1]), std::stod(failsafe[1])) << plant_log;
  EXPECT_NEAR(std::stod(json_value(summary, "duration_s")), std::stod(end[1]), 0.05)
      << "the judge stopped before the plant's end: " << summary;
  EXPECT_NE(summary.find("\"restarts\": []"), std::string::npos) << "nothing was restarted: " << summary;
}

TEST_F(MainJob, TwoLockstepRunsRecordIdenticalStreams) {
  ASSERT_EQ(run("hover_nominal", "known", out_ + "/a"), run("hover_nominal", "known", out_ + "/b"));
  for (const char* topic : {"VehicleState", "SensorData", "WrenchSetpoint", "ActuatorCommand"}) {
    const std::string a = read_file(out_ + "/a/hover_nominal/nominal/recording/" + topic + ".csv");
    const std::string b = read_file(out_ + "/b/hover_nominal/nominal/recording/" + topic + ".csv");
    ASSERT_GT(a.size(), 1000u) << topic << " was not recorded";
    EXPECT_TRUE(a == b) << topic << ".csv differs between two runs of the same scenario";
  }
  // Ten detector processes write PairResidual: the recorder interleaves them in arrival
  // order, so the two runs must hold the same rows, in whatever order.
  const auto rows = [&](const std::string& run) {
    std::istringstream in(read_file(out_ + "/" + run + "/hover_nominal/nominal/recording/PairResidual.csv"));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::sort(lines.begin(), lines.end());
    return lines;
  };
  const std::vector<std::string> a = rows("a");
  ASSERT_GT(a.size(), 1000u) << "PairResidual was not recorded";
  EXPECT_TRUE(a == rows("b")) << "the detectors' residuals differ between two runs of the same scenario";
}

TEST_F(MainJob, SensorsFileReachesEveryProcess) {
  // Without actuator feedback the identifier names the cruise motor loss from the wrench
  // residual alone (docs/IDENTIFICATION.md); the recorded SensorData carries no feedback.
  EXPECT_EQ(run("cruise_motor_loss", "identified", out_, {"--sensors", "config/sensing/no_actuator_feedback.yaml"}), 0);
  const std::string dir = out_ + "/cruise_motor_loss/identified";
  EXPECT_EQ(json_value(read_file(dir + "/summary.json"), "passed"), "true");
  std::istringstream data(read_file(dir + "/recording/SensorData.csv"));
  std::string header, row;
  ASSERT_TRUE(std::getline(data, header));
  std::vector<std::size_t> valid_columns;
  std::istringstream names(header);
  std::size_t column = 0;
  for (std::string name; std::getline(names, name, ','); ++column) {
    if (name.rfind("actuator_feedback_valid[", 0) == 0) valid_columns.push_back(column);
  }
  ASSERT_FALSE(valid_columns.empty());
  int rows = 0;
  while (std::getline(data, row) && rows < 2000) {
    std::vector<std::string> cells;
    std::istringstream r(row);
    for (std::string cell; std::getline(r, cell, ',');) cells.push_back(cell);
    for (std::size_t c : valid_columns) ASSERT_EQ(cells.at(c), "0") << "feedback in SensorData: " << row;
    ++rows;
  }
  EXPECT_EQ(rows, 2000);
  EXPECT_EQ(run("cruise_motor_loss", "known", out_, {"--sensors", "/nonexistent.yaml"}), 2);
}

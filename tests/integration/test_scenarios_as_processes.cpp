// Every scenario of config/scenarios/ flown as the product flies it: deploy/run.sh, every
// component its own process over DDS, in lockstep. Each run must pass its own criteria
// (failures known to the allocator, and named by the identifier process; nominal
// scenarios as nominal runs, with and without the identifier on board), and its actuator
// commands must equal, step by step, those of the same scenario flown in one process
// (ClosedLoop): the in-process loop is the tuning tool, and it is only worth anything while
// it flies what the processes fly. A new scenario file is flown here without a line changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "main_job_support.hpp"
#include "vtol/scenario/closed_loop.hpp"

namespace {

using vtol::scenario::FaultKnowledge;

struct Case {
  std::string scenario;
  std::string knowledge;  // run.sh's --knowledge: known or identified
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.scenario << " (" << c.knowledge << ")"; }

std::vector<Case> every_scenario() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VTOL_SOURCE_DIR) + "/config/scenarios")) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::vector<Case> cases;
  for (const std::string& n : names) {
    for (const char* k : {"known", "identified"}) cases.push_back({n, k});
  }
  return cases;
}

class FlownAsProcesses : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    vtol::testing::isolate_dds_domain();
    out_ = ::testing::TempDir() + "/vtol_scenarios_" + std::to_string(getpid());
    std::filesystem::remove_all(out_);
  }
  void TearDown() override { std::filesystem::remove_all(out_); }
  std::string out_;
};

TEST_P(FlownAsProcesses, PassesAndProcessesMatchInProcess) {
  const Case& c = GetParam();
  const vtol::scenario::ScenarioSetup setup = vtol::scenario::load_scenario_setup(vtol::scenario::scenario_file_for(c.scenario));
  const bool nominal = setup.faults.empty();
  const std::string dir = out_ + "/" + c.scenario + "/" + (nominal ? "nominal" : c.knowledge);

  EXPECT_EQ(vtol::testing::run_main_job(c.scenario, c.knowledge, out_), 0) << "run.sh reported a failed run";
  const std::string summary = vtol::testing::read_file(dir + "/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary.json in " << dir;
  EXPECT_EQ(vtol::testing::json_value(summary, "passed"), "true") << summary;
  EXPECT_EQ(vtol::testing::json_value(summary, "crashed"), "false") << summary;
  if (nominal && c.knowledge == "identified") {
    // The identifier flew along and must not have named anything in a healthy flight.
    const std::string reports = vtol::testing::read_file(dir + "/recording/FaultReport.csv");
    EXPECT_EQ(std::count(reports.begin(), reports.end(), '\n'), 1) << "a FaultReport in a nominal flight:\n" << reports;
  }

  // The same scenario in one process, step by step.
  const FaultKnowledge knowledge = c.knowledge == "identified" ? FaultKnowledge::kIdentified : FaultKnowledge::kKnown;
  vtol::scenario::ClosedLoop loop(setup, {knowledge, true, true});
  loop.run();
  const auto recorded = vtol::testing::recorded_commands(dir + "/recording/ActuatorCommand.csv");
  const std::vector<vtol::scenario::TraceRow>& trace = loop.trace();
  ASSERT_FALSE(trace.empty());
  const int actuators = setup.vehicle.actuator_count();
  // The solver converges to tol 1e-8 on commands normalised by their range: a difference a
  // few orders above that is a different flight, not rounding.
  constexpr double kTolerance = 1e-6;
  int compared = 0;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const auto it = recorded.find(static_cast<long long>(k));
    ASSERT_NE(it, recorded.end()) << "no ActuatorCommand of step " << k << " recorded";
    ASSERT_EQ(static_cast<int>(it->second.size()), actuators);
    for (int i = 0; i < actuators; ++i) {
      const auto& a = setup.vehicle.actuators[static_cast<std::size_t>(i)];
      const double difference = std::abs(it->second[static_cast<std::size_t>(i)] - trace[k].command[i]) / (a.max - a.min);
      ASSERT_LE(difference, kTolerance) << "step " << k << " (" << trace[k].time_s << " s), " << a.name
                                        << ": processes " << it->second[static_cast<std::size_t>(i)] << ", in process "
                                        << trace[k].command[i];
    }
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int>(trace.size()));
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) { return info.param.scenario + "_" + info.param.knowledge; }

INSTANTIATE_TEST_SUITE_P(EveryScenario, FlownAsProcesses, ::testing::ValuesIn(every_scenario()), case_name);

}  // namespace

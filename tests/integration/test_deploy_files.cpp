// The deployment files: deploy/component.sh is the one place that starts a component for a
// scenario (deploy/run.sh and every compose service go through it), so what it derives from
// each scenario must be the scenario's own plant file, duration and configuration files; and
// the compose file must be valid and start every service through it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "main_job_support.hpp"
#include "vtol/scenario/scenario_definition.hpp"

namespace {

using namespace std::chrono_literals;
using vtol::testing::ChildProcess;

// Runs a command from the source tree; its stdout lines and exit code.
std::pair<std::vector<std::string>, int> run(const std::vector<std::string>& argv, const std::vector<std::string>& env = {}) {
  ChildProcess child(argv, env);
  std::vector<std::string> lines;
  while (auto line = child.read_line(60s)) lines.push_back(*line);
  const auto rc = child.wait(30s);
  return {lines, rc ? *rc : -1};
}

std::map<std::string, std::string> key_values(const std::vector<std::string>& lines) {
  std::map<std::string, std::string> out;
  for (const std::string& l : lines) {
    const auto eq = l.find('=');
    if (eq != std::string::npos) out[l.substr(0, eq)] = l.substr(eq + 1);
  }
  return out;
}

TEST(DeployFiles, ComponentShDerivesEveryScenariosPlantFileDurationAndFiles) {
  int scenarios = 0;
  for (const auto& entry : std::filesystem::directory_iterator("config/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const auto definition = vtol::scenario::load_scenario_definition(entry.path().string());
    const auto [lines, rc] = run({"/bin/bash", "deploy/component.sh", "describe"},
                                 {"SCENARIO=" + name, std::string("VTOL_BIN=") + VTOL_BIN_DIR});
    ASSERT_EQ(rc, 0);
    auto v = key_values(lines);
    EXPECT_EQ(v["sim_file"], definition.sim_file);
    EXPECT_NEAR(std::stod(v["duration_s"]), definition.run_duration_s(), 1e-6);
    EXPECT_EQ(v["sensors_file"], definition.files.sensors);
    EXPECT_EQ(v["controller_file"], definition.files.controller);
    EXPECT_EQ(v["allocation_file"], definition.files.allocation);
    EXPECT_EQ(v["run_dir"], "out/" + definition.name + "/" + (v["failure"] == "yes" ? "known" : "nominal"));
    ++scenarios;
  }
  EXPECT_GE(scenarios, 7);
  // A bad setting is named and exits 2.
  EXPECT_EQ(run({"/bin/bash", "deploy/component.sh", "describe"}, {"SCENARIO=no_such_scenario"}).second, 2);
  EXPECT_EQ(run({"/bin/bash", "deploy/component.sh", "plant"}, {"MODE=sometimes", std::string("VTOL_BIN=") + VTOL_BIN_DIR}).second, 2);
}

TEST(DeployFiles, ComposeFileIsValidAndStartsEveryServiceThroughComponentSh) {
  if (run({"/bin/sh", "-c", "command -v docker-compose"}).second != 0) {
    GTEST_SKIP() << "docker-compose is not installed (tools/bootstrap.sh installs it)";
  }
  EXPECT_EQ(run({"/bin/sh", "-c", "docker-compose -f deploy/docker-compose.yml config -q"}).second, 0);
  const auto [services, rc] =
      run({"/bin/sh", "-c", "docker-compose -f deploy/docker-compose.yml --profile identified config --services"});
  ASSERT_EQ(rc, 0);
  std::vector<std::string> sorted = services;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"allocator", "controller", "detectors", "identifier", "plant", "recorder",
                                              "scenario", "sensing"}));
  const std::string compose = vtol::testing::read_file("deploy/docker-compose.yml");
  for (const std::string& s : services) {
    EXPECT_NE(compose.find("command: [\"deploy/component.sh\", \"" + s + "\"]"), std::string::npos)
        << "service " << s << " does not start through deploy/component.sh";
  }
}

}  // namespace

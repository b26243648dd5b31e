// Shared set-up of the multi-process plant tests: a DDS domain of the test's own, the
// test process as the lockstep commander, vtol-plant (and vtol-sensing) as real children
// with their log lines readable, and the hover trim the commander flies.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim_test_support.hpp"
#include "vtol/common/participant.hpp"
#include "vtol/sim/testing/lockstep_commander.hpp"
#include "vtol/sim/trim.hpp"
#include "vtol/testing/child_process.hpp"

namespace vtol::sim::test {

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;

// The hover trim of the plant's own force models, as a 12-value command.
inline std::vector<double> hover_trim_command() {
  const StaticForceModel model(tiltrotor(), plant_config().rotor_drag_coefficient);
  const TrimResult trim = solve_hover_trim(model);
  EXPECT_TRUE(trim.converged);
  return std::vector<double>(trim.actuators.data(), trim.actuators.data() + tiltrotor().actuator_count());
}

// A child whose stderr (its log) is read with its stdout.
inline std::unique_ptr<ChildProcess> start_logged(const std::string& binary, const std::vector<std::string>& args) {
  std::string command = "exec " + bin_path(binary);
  for (const auto& a : args) command += " '" + a + "'";
  return std::make_unique<ChildProcess>(std::vector<std::string>{"/bin/sh", "-c", command + " 2>&1"});
}

// Reads lines until `text` appears, keeping every line read in `seen`.
inline bool read_until(ChildProcess& child, const std::string& text, std::chrono::milliseconds timeout,
                       std::vector<std::string>* seen = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto line = child.read_line(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
    if (!line) return false;
    if (seen) seen->push_back(*line);
    if (line->find(text) != std::string::npos) return true;
  }
  return false;
}

class PlantProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vtol::testing::isolate_dds_domain();
    participant = std::make_unique<bus::Participant>();
  }

  // Answers every step with `command_for(step)` until the final step; returns the number of
  // distinct steps answered, -1 when the plant went silent.
  static long fly(testing::LockstepCommander& commander, const std::function<std::vector<double>(std::uint64_t)>& command_for,
                  double silence_timeout_s = 10.0) {
    long steps = 0;
    while (auto s = commander.next_step(silence_timeout_s)) {
      if (!s->repeated) ++steps;
      if (!s->final_step) commander.write_command(s->step, command_for(s->step));
      commander.ack(s->step);
      if (s->final_step) return steps;
    }
    return -1;
  }

  std::unique_ptr<bus::Participant> participant;
};

}  // namespace vtol::sim::test

#include "vtol/sim/testing/lockstep_commander.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "vtol/common/shutdown.hpp"

namespace vtol::sim::testing {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

LockstepCommander::LockstepCommander(bus::Participant& participant, std::string component, bool keep_truth)
    : participant_(participant),
      component_(std::move(component)),
      keep_truth_(keep_truth),
      sim_step_(participant, "SimStep"),
      vehicle_state_(participant, "VehicleState"),
      actuator_state_(participant, "ActuatorState"),
      command_(participant, "ActuatorCommand"),
      waitset_(participant) {
  waitset_.attach(sim_step_);
}

bool LockstepCommander::wait_for_plant(double timeout_s) {
  const auto start = Clock::now();
  while (seconds_since(start) < timeout_s && !ShutdownSignal::requested()) {
    if (sim_step_.status().matched_writers > 0 && vehicle_state_.status().matched_writers > 0 &&
        actuator_state_.status().matched_writers > 0) {
      if (!ack_) ack_.emplace(participant_, component_);
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::optional<LockstepCommander::Step> LockstepCommander::next_step(double timeout_s) {
  const auto start = Clock::now();
  for (;;) {
    std::optional<Step> got;
    sim_step_.take_each([&](const vtol_msg_SimStep& s) {
      if (last_step_ && s.header.step < *last_step_) return;
      got = Step{s.header.step, static_cast<bool>(s.final_step), last_step_ && s.header.step == *last_step_};
      last_step_ = s.header.step;
    });
    if (got) {
      drain_truth();
      return got;
    }
    const double left = timeout_s - seconds_since(start);
    if (left <= 0.0 || ShutdownSignal::requested()) return std::nullopt;
    waitset_.wait(std::min(left, 0.1));
  }
}

void LockstepCommander::write_command(std::uint64_t step, const std::vector<double>& values) {
  bus::stamp(command_msg_, step, 0, component_);
  command_msg_.count = static_cast<int32_t>(values.size());
  for (std::size_t i = 0; i < values.size() && i < vtol_msg_MAX_ACTUATORS; ++i) command_msg_.command[i] = values[i];
  command_.write(command_msg_);
}

void LockstepCommander::ack(std::uint64_t step) {
  if (ack_) ack_->ack(step);
}

void LockstepCommander::command_and_ack(std::uint64_t step, const std::vector<double>& values) {
  write_command(step, values);
  ack(step);
}

void LockstepCommander::drain_truth() {
  vehicle_state_.take_each([&](const vtol_msg_VehicleState& s) {
    if (keep_truth_) vehicle_states_.push_back(s);
  });
  actuator_state_.take_each([&](const vtol_msg_ActuatorState& s) {
    if (keep_truth_) actuator_states_.push_back(s);
  });
}

}  // namespace vtol::sim::testing

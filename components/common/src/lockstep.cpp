#include "vtol/common/lockstep.hpp"

#include <chrono>
#include <thread>

namespace vtol::bus {

StepAcknowledger::StepAcknowledger(Participant& p, std::string component)
    : component_(std::move(component)), writer_(p, "StepAck") {
  std::snprintf(sample_.component, sizeof sample_.component, "%s", component_.c_str());
  std::snprintf(sample_.header.source, sizeof sample_.header.source, "%s", component_.c_str());
}

void StepAcknowledger::ack(uint64_t step) {
  sample_.header.step = step;
  writer_.write(sample_);
}

LockstepBarrier::LockstepBarrier(Participant& p, std::vector<std::string> expected_components)
    : expected_(std::move(expected_components)), reader_(p, "StepAck"), waitset_(p) {
  waitset_.attach(reader_);
}

void LockstepBarrier::drain() {
  reader_.take_each([&](const vtol_msg_StepAck& a) { acks_[a.header.step].insert(a.component); });
}

std::vector<std::string> LockstepBarrier::wait_all(uint64_t step, double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::vector<std::string> missing;
  for (;;) {
    drain();
    missing.clear();
    const auto& got = acks_[step];
    for (const auto& c : expected_) {
      if (!got.count(c)) missing.push_back(c);
    }
    if (missing.empty()) {
      // Older steps can no longer matter.
      acks_.erase(acks_.begin(), acks_.upper_bound(step));
      return missing;
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) return missing;
    waitset_.wait(left);
  }
}

bool LockstepBarrier::wait_discovered(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader_.status().matched_writers >= expected_.size()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace vtol::bus

#include "vtol/common/lockstep.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <thread>

namespace vtol::bus {

StepAcknowledger::StepAcknowledger(Participant& p, std::string component)
    : component_(std::move(component)), writer_(p, "StepAck") {
  std::snprintf(sample_.component, sizeof sample_.component, "%s", component_.c_str());
  std::snprintf(sample_.header.source, sizeof sample_.header.source, "%s", component_.c_str());
}

void StepAcknowledger::ack(uint64_t step, uint64_t next_step) {
  sample_.header.step = step;
  sample_.next_step = next_step > step ? next_step : step + 1;
  writer_.write(sample_);
}

LockstepBarrier::LockstepBarrier(Participant& p, std::vector<std::string> expected_components,
                                 std::vector<std::string> observers)
    : expected_(std::move(expected_components)), observers_(observers.begin(), observers.end()), reader_(p, "StepAck"),
      waitset_(p) {
  for (const auto& o : observers) {
    if (std::find(expected_.begin(), expected_.end(), o) == expected_.end()) expected_.push_back(o);
  }
  waitset_.attach(reader_);
}

void LockstepBarrier::drain() {
  reader_.take_each([&](const vtol_msg_StepAck& a, const dds_sample_info_t& info) {
    acks_[a.header.step].insert(a.component);
    // The newest ack says when to wait next (a re-sent older step's answer changes nothing).
    const auto known = excused_.find(a.component);
    if (known == excused_.end() || a.header.step >= known->second.after) {
      excused_[a.component] = {a.header.step, std::max(a.next_step, a.header.step + 1)};
    }
    if (trace_ && trace_->enabled()) {
      const char*& event = ack_event_[a.component];
      if (event == nullptr) event = trace_->intern(std::string("ack:") + a.component);
      trace_->mark(a.header.step, event);
    }
    if (observers_.count(a.component)) writer_of_[a.component] = info.publication_handle;
  });
}

void LockstepBarrier::drop_lost_observers() {
  if (writer_of_.empty()) return;
  std::array<dds_instance_handle_t, 64> matched{};
  const dds_return_t n = dds_get_matched_publications(reader_.handle(), matched.data(), matched.size());
  if (n < 0 || static_cast<std::size_t>(n) > matched.size()) return;  // cannot tell: drop nobody
  for (auto it = writer_of_.begin(); it != writer_of_.end();) {
    if (std::find(matched.begin(), matched.begin() + n, it->second) != matched.begin() + n) {
      ++it;
      continue;
    }
    expected_.erase(std::remove(expected_.begin(), expected_.end(), it->first), expected_.end());
    observers_.erase(it->first);
    dropped_.push_back(it->first);
    it = writer_of_.erase(it);
  }
}

std::vector<std::string> LockstepBarrier::take_dropped() {
  std::vector<std::string> d;
  d.swap(dropped_);
  return d;
}

std::vector<std::string> LockstepBarrier::wait_all(uint64_t step, double timeout_s, bool final_step) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::vector<std::string> missing;
  for (;;) {
    drain();
    missing.clear();
    drop_lost_observers();
    const auto& got = acks_[step];
    for (const auto& c : expected_) {
      if (got.count(c)) continue;
      const auto e = excused_.find(c);
      if (final_step || e == excused_.end() || step <= e->second.after || step >= e->second.until) missing.push_back(c);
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

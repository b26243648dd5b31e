// Polls a condition until it holds or time runs out: discovery across processes has no
// event a test can wait on, only states it can read (matched readers and writers).
#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace vtol::testing {

// True once `condition` holds, polled every 10 ms; false when `within` passed first.
inline bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds within) {
  const auto until = std::chrono::steady_clock::now() + within;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace vtol::testing

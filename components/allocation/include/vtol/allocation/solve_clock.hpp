// The time source of a solve's budget, injected so the core reads no clock of its own:
// nodes and benchmarks pass SteadySolveClock, tests a scripted clock.
#pragma once

#include <chrono>
#include <cstdint>

namespace vtol::allocation {

class SolveClock {
 public:
  virtual ~SolveClock() = default;
  virtual std::int64_t now_ns() const = 0;  // monotonic
};

// std::chrono::steady_clock, for the process edge (node, benchmark).
class SteadySolveClock final : public SolveClock {
 public:
  std::int64_t now_ns() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

// Time budget of one solve: started at start_ns, over after budget_us.
struct SolveBudget {
  const SolveClock* clock = nullptr;
  std::int64_t start_ns = 0;
  double budget_us = 0.0;

  double elapsed_us() const { return clock ? 1e-3 * static_cast<double>(clock->now_ns() - start_ns) : 0.0; }
  bool exceeded() const { return clock && elapsed_us() > budget_us; }
};

}  // namespace vtol::allocation

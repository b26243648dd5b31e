// The core's per-step work allocates nothing: with the active-set and baseline solvers a
// control step (faults included, once the fault set is known) makes no heap allocation.
// This binary replaces the global operator new to count.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_support.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vtol::allocation {
namespace {

using namespace testing;

TEST(NoAllocation, AControlStepAllocatesNothing) {
  {  // the counter sees allocations at all
    const long before = allocations.load();
    int* volatile probe = new int(1);
    delete probe;
    ASSERT_EQ(allocations.load() - before, 1);
  }
  const auto& v = test_vehicle();
  const AllocationConfig config = test_config();
  ScriptedClock clock;
  const auto points = reference_operating_points(v);
  const vehicle::EffectivenessModel model(v);
  for (SolverKind kind : {SolverKind::kActiveSet, SolverKind::kPseudoInverse, SolverKind::kLeastNorm}) {
    Allocator allocator(v, config, clock, kind);
    for (const ReferenceOperatingPoint& point : points) {
      for (const FaultCase& fault_case : single_failure_cases(v, point)) {
        ActuatorVector previous = point.command;
        // Prepared outside the measured calls: the requests and the first sight of the faults.
        std::vector<AllocationRequest> requests;
        for (int step = 0; step < 10; ++step) {
          requests.push_back(sequence_request(v, model, point, fault_case,
                                              step % 2 ? SequenceKind::kSaturated : SequenceKind::kTracking, step,
                                              config.control_period_s, previous));
        }
        allocator.allocate(requests[0], fault_case.faults);
        const long before = allocations.load();
        for (AllocationRequest& request : requests) {
          request.operating_point = operating_point_at(previous, point.dynamic_pressure_pa);
          previous = allocator.allocate(request, fault_case.faults).command;
        }
        EXPECT_EQ(allocations.load() - before, 0) << solver_name(kind) << " " << point.name << " " << fault_case.name;
      }
    }
  }
}

}  // namespace
}  // namespace vtol::allocation

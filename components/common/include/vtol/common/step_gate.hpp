// The gate on a hosted component's trigger (bus::ComponentHost): which samples wake its loop.
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <cstdint>

namespace vtol::bus {

// What wakes a host's loop for its trigger: a sample of a step >= `from` (the next step the
// component consumes: a detector sleeps through the frames between its frame rate's ticks,
// taken in order with the next one it wakes for), or of step `again` (the step computed last,
// which the plant may re-send). Cyclone's query-condition filter takes no argument, so the
// two steps live in one of kSlots static slots per sample type; without a free slot the
// host wakes for every sample (available() false).
template <typename T>
class StepGate {
 public:
  static constexpr int kSlots = 8;
  StepGate() {
    for (int i = 0; i < kSlots && slot_ < 0; ++i) {
      if (!used_[i].exchange(true)) slot_ = i;
    }
    if (slot_ >= 0) open(0, 0);
  }
  ~StepGate() {
    if (slot_ >= 0) used_[slot_].store(false);
  }
  StepGate(const StepGate&) = delete;
  StepGate& operator=(const StepGate&) = delete;
  bool available() const { return slot_ >= 0; }
  dds_querycondition_filter_fn filter() const { return kFilters[slot_]; }
  void open(uint64_t from, uint64_t again) {
    again_[slot_].store(again, std::memory_order_relaxed);
    from_[slot_].store(from, std::memory_order_relaxed);
  }

 private:
  template <int S>
  static bool pass(const void* sample) {
    const uint64_t step = static_cast<const T*>(sample)->header.step;
    return step >= from_[S].load(std::memory_order_relaxed) || step == again_[S].load(std::memory_order_relaxed);
  }
  static constexpr dds_querycondition_filter_fn kFilters[kSlots] = {&pass<0>, &pass<1>, &pass<2>, &pass<3>,
                                                                    &pass<4>, &pass<5>, &pass<6>, &pass<7>};
  inline static std::atomic<uint64_t> from_[kSlots]{};
  inline static std::atomic<uint64_t> again_[kSlots]{};
  inline static std::atomic<bool> used_[kSlots]{};
  int slot_ = -1;
};

}  // namespace vtol::bus

// Fixed-capacity history of the most recent samples of one signal: ago(0) is the newest.
// Storage is reserved at construction; push() never allocates. It does not interpolate or
// know about time stamps: one entry per sample.
#pragma once

#include <cstddef>
#include <vector>

namespace vtol::detection {

class SampleHistory {
 public:
  explicit SampleHistory(std::size_t capacity = 1) : values_(capacity == 0 ? 1 : capacity, 0.0) {}

  void push(double value) {
    head_ = (head_ + 1) % values_.size();
    values_[head_] = value;
    if (count_ < values_.size()) ++count_;
  }
  // Value `k` samples before the newest (k < capacity); 0.0 before enough samples arrived.
  double ago(std::size_t k) const { return values_[(head_ + values_.size() - k) % values_.size()]; }
  std::size_t count() const { return count_; }
  std::size_t capacity() const { return values_.size(); }
  void clear() {
    count_ = 0;
    for (double& v : values_) v = 0.0;
  }

 private:
  std::vector<double> values_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace vtol::detection

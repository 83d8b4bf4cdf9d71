#pragma once
// The recent truth samples, to look up (or interpolate) the truth at the
// time of a solution. Fixed capacity, no allocation after construction.
#include <optional>
#include <vector>

#include "imanav/nav/types.hpp"

namespace imanav::metrics {

class TruthBuffer {
 public:
  explicit TruthBuffer(std::size_t capacity = 1024) : ring_(capacity) {}
  void push(const nav::NavState& s);
  // Exact match, or linear/slerp interpolation between bracketing samples.
  std::optional<nav::NavState> at(Timestamp t) const;
  bool empty() const { return size_ == 0; }
  Timestamp latest() const;

 private:
  const nav::NavState& item(std::size_t k) const {
    const std::size_t i = head_ + k;  // < 2 ring_.size()
    return ring_[i < ring_.size() ? i : i - ring_.size()];
  }
  std::vector<nav::NavState> ring_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace imanav::metrics

#pragma once
// A FIFO of StreamEvents over storage allocated up front. It grows only when
// more events are pending than it was sized for, which the reader avoids in
// the steady state (it refills the ring only when it is empty).
#include <cstddef>
#include <vector>

#include "imanav/dds/stream_event.hpp"

namespace imanav::dds {

class EventRing {
 public:
  explicit EventRing(std::size_t capacity) : slots_(capacity) {}

  bool empty() const { return size_ == 0; }

  // A slot at the back, holding whatever it held before: set every field.
  StreamEvent& push() {
    if (size_ == slots_.size()) grow();
    StreamEvent& e = slots_[(head_ + size_) % slots_.size()];
    ++size_;
    return e;
  }

  // The k-th event from the back (0: the last pushed); k < size.
  StreamEvent& fromBack(std::size_t k) { return slots_[(head_ + size_ - 1 - k) % slots_.size()]; }
  void dropBack() { --size_; }

  bool pop(StreamEvent& out) {
    if (size_ == 0) return false;
    out = slots_[head_];
    head_ = (head_ + 1) % slots_.size();
    --size_;
    return true;
  }

 private:
  void grow() {
    std::vector<StreamEvent> bigger(slots_.size() * 2);
    for (std::size_t i = 0; i < size_; ++i) bigger[i] = slots_[(head_ + i) % slots_.size()];
    slots_.swap(bigger);
    head_ = 0;
  }

  std::vector<StreamEvent> slots_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace imanav::dds

#include "truth_buffer.hpp"

#include <algorithm>

namespace imanav::metrics {

void TruthBuffer::push(const nav::NavState& s) {
  if (size_ == ring_.size()) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
  ring_[(head_ + size_) % ring_.size()] = s;
  ++size_;
}

Timestamp TruthBuffer::latest() const { return item(size_ - 1).t; }

std::optional<nav::NavState> TruthBuffer::at(Timestamp t) const {
  if (size_ == 0 || t < item(0).t || t > latest()) return std::nullopt;
  if (t == latest()) return item(size_ - 1);  // the usual case: a solution of the newest epoch
  std::size_t lo = 0, hi = size_ - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (item(mid).t <= t ? lo : hi) = mid;
  }
  if (item(lo).t == t) return item(lo);
  if (item(hi).t == t) return item(hi);
  const nav::NavState& a = item(lo);
  const nav::NavState& b = item(hi);
  const double w = static_cast<double>(t - a.t) / static_cast<double>(b.t - a.t);
  nav::NavState s;
  s.t = t;
  s.q_nb = a.q_nb.slerp(w, b.q_nb);
  s.vel_enu = a.vel_enu + w * (b.vel_enu - a.vel_enu);
  s.llh = a.llh + w * (b.llh - a.llh);
  return s;
}

}  // namespace imanav::metrics

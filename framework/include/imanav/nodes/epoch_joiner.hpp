#pragma once
// Node SDK: joins the inputs of one time stamp into an epoch.
//
// Order contract of the runtime (both executors, in one process or over
// DDS): a node receives its inputs in time-stamp order; inputs with equal
// time stamps arrive in the order of the node's declared input ports
// (PluginDescriptor::ports), and within a fan-in port in channel order; a
// feedback input stamped t arrives after every other input stamped <= t
// and before any stamped > t. A node that needs "a GNSS fix before the
// epoch it belongs to" declares the GNSS port first; a node that joins
// parts of an epoch with this class does not depend on the order of the
// parts at all.
//
// Usage: need() every part an epoch requires (a solution per IMU, a sample,
// ...), then per input: at(t) with its time stamp and add(part); add()
// returns true when the epoch is complete (the parts are then cleared). An
// input of a newer time stamp closes the open epoch as incomplete (counted).
#include <bitset>
#include <cstdint>

#include "imanav/time.hpp"

namespace imanav::nodes {

class EpochJoiner {
 public:
  static constexpr int kMaxParts = 192;

  // Whether `part` is required for an epoch to be complete.
  void need(int part, bool needed = true) { need_.set(static_cast<std::size_t>(part), needed); }
  // No part has arrived and none is required; counters cleared.
  void clear() {
    need_.reset();
    have_.reset();
    incomplete_ = 0;
  }

  // An input stamped t: if an epoch of another time stamp is open, it is
  // closed as incomplete (returns true).
  bool at(Timestamp t) {
    const bool closed = have_.any() && t != t_;
    if (closed) {
      ++incomplete_;
      have_.reset();
    }
    t_ = t;
    return closed;
  }
  // `part` of the epoch at() arrived; true if the epoch is now complete.
  bool add(int part) {
    have_.set(static_cast<std::size_t>(part));
    if ((have_ & need_) != need_) return false;
    have_.reset();
    return true;
  }
  Timestamp time() const { return t_; }
  std::uint64_t incomplete() const { return incomplete_; }

 private:
  std::bitset<kMaxParts> need_, have_;
  Timestamp t_ = 0;
  std::uint64_t incomplete_ = 0;
};

}  // namespace imanav::nodes

#pragma once
// A GNSS fix waiting for its IMU epoch. Layers 2 and 3 process a fix at the
// first epoch whose time stamp is >= the fix time (docs/fusion.md, "GNSS
// timing"); until then it is held here. A newer fix that arrives while one is
// still held replaces it, and the replaced fix is counted, so that no fix is
// dropped silently.
#include <cstdint>

#include "imanav/nav/types.hpp"
#include "imanav/time.hpp"

namespace imanav::fusion {

class PendingFix {
 public:
  void hold(const nav::GnssMeasurement& fix) {
    if (held_) ++replaced_;
    fix_ = fix;
    held_ = true;
  }
  bool held() const { return held_; }
  // The held fix if it is due at an epoch stamped t (released), else nullptr.
  const nav::GnssMeasurement* takeDue(Timestamp t) {
    if (!held_ || fix_.t > t) return nullptr;
    held_ = false;
    return &fix_;
  }
  // Fixes replaced by a newer one before their epoch came.
  std::uint64_t replaced() const { return replaced_; }
  void clear() {
    held_ = false;
    replaced_ = 0;
  }

 private:
  nav::GnssMeasurement fix_;
  bool held_ = false;
  std::uint64_t replaced_ = 0;
};

}  // namespace imanav::fusion

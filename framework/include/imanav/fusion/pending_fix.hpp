#pragma once
// A GNSS fix waiting for its IMU epoch. Layers 2 and 3 process a fix at the
// first epoch whose time stamp is >= the fix time (docs/fusion.md, "GNSS
// timing"), carried to that epoch by fixAtEpoch; until then it is held here. A newer fix that arrives while one is
// still held replaces it, and the replaced fix is counted, so that no fix is
// dropped silently.
#include <cstdint>

#include "imanav/nav/earth.hpp"
#include "imanav/nav/types.hpp"
#include "imanav/time.hpp"

namespace imanav::fusion {

// A fix stamped between IMU epochs, used at the epoch of `nominal` after it:
// its position carried over the gap (at most one IMU interval) with its own
// velocity, or the solution's when it has none; the error is a dt^2/2, 0.05 mm
// for 1 m/s^2 over 10 ms. A fix on the epoch is returned as it is.
inline nav::GnssMeasurement fixAtEpoch(const nav::GnssMeasurement& fix, const nav::NavState& nominal) {
  if (fix.t == nominal.t || !fix.valid || !fix.llh.allFinite()) return fix;
  const bool own = fix.has_velocity && fix.vel_enu.allFinite();
  nav::GnssMeasurement moved = fix;
  moved.llh += nav::enuToLlhDelta(fix.llh, (own ? fix.vel_enu : nominal.vel_enu) * toSeconds(nominal.t - fix.t));
  return moved;
}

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

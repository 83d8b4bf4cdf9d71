#pragma once
// Layer 2, the IMA compensation fusion layer (sec. II.C), epoch by epoch:
// the array's decisions (which IMUs stay in eq. 22, fault_detector.hpp), the
// array fusion of eq. (22), the GNSS offset of eq. (21) at the epoch of a
// fix (held in a PendingFix until then), eq. (23), and the switch to a new
// reference IMU when the reference is isolated. The `ima_compensation` node
// plugin and ThreeLayerEngine both run it. Sized at construction; nothing
// allocates per epoch.
#include <array>
#include <vector>

#include "imanav/fusion/compensation.hpp"
#include "imanav/fusion/fault_detector.hpp"
#include "imanav/fusion/pending_fix.hpp"

namespace imanav::fusion {

struct CompensationLayerConfig {
  int imu_count = 5;      // S + 1, at most kMaxImus
  int reference_imu = 0;  // sec. II.B: any IMU may be the reference
  CompensationConfig compensation;
  FaultConfig fault;
  // When the reference is isolated, switch to another one (its layer-1
  // filters must then see the new reference's solution: ThreeLayerEngine
  // does, the layered graph through a reference_selector node). Off: the
  // others stay fused through their estimates against the isolated one.
  bool switch_reference = true;
};

class CompensationLayer {
 public:
  // Throws std::invalid_argument for an imu_count or reference out of range.
  explicit CompensationLayer(const CompensationLayerConfig& config);

  // Every IMU included, the configured reference, detection windows, offset
  // and held fix cleared.
  void reset();

  int imuCount() const { return n_; }
  int reference() const { return compensation_.reference(); }

  // Inputs of an epoch: IMU i's strapdown solution and its layer-1 outcome
  // (ok: the local filter succeeded with a finite NIS).
  void setSolution(int i, const nav::NavState& nav) { nav_[idx(i)] = nav; }
  void setLocal(int i, bool ok, const Vector9d& xhat, double nis);

  // Tests 1-2 of fault_detector.hpp for the epoch's layer-1 outcomes; true
  // if the reference, not the IMUs, was found at fault (then call
  // switchReference, or report that the reference cannot be switched).
  bool assessLocalUpdates(Timestamp t);
  // Test 3 over the included IMUs; updates the included set. Returns the IMU
  // excluded by it, or -1.
  int checkArray(Timestamp t);
  // An exclusion found elsewhere (a failed mechanization); false if the
  // detector is off or min_included forbids it.
  bool exclude(int i, ExclusionReason reason, Timestamp t, const char* detail);
  // IMU i's producer was lost (a process gone, docs/distributed.md): it
  // leaves the array at once, whatever the fault settings.
  void markLost(int i, Timestamp t, const char* detail);
  // IMU i's producer is back: healthy and included again.
  void readmit(int i);
  // The included IMU with the most consistent innovations becomes the
  // reference; the relative errors are re-expressed against it (X_i = the
  // measured difference of the solutions) and the detection windows
  // restart. Returns the new reference, or -1 if no IMU qualifies or
  // switch_reference is off.
  int switchReference();
  bool switchesReference() const { return switch_reference_; }

  // eq. (22) over the included IMUs.
  const nav::NavState& fuse();
  // eq. (22), then eq. (21) if the held fix is due at t. True if a fix entered eq. (21).
  bool fuseEpoch(Timestamp t);
  // eq. (21) with `fix` about the last fused solution.
  const Vector6d& applyFix(const nav::GnssMeasurement& fix);
  void holdFix(const nav::GnssMeasurement& fix) { pending_.hold(fix); }
  // Closed loop: every IMU was re-centred on `fused`; the relative errors
  // and dY are zero again and Y_IMA hat is `fused`.
  void recentre(const nav::NavState& fused);

  const nav::NavState& fused() const { return compensation_.fused(); }  // Y_IMA hat
  nav::NavState compensated() const { return compensation_.compensated(); }  // Y*_IMA, eq. (23)
  const ImaCompensation& compensation() const { return compensation_; }
  const ImuHealth& health(int i) const { return health_[idx(i)]; }
  const bool* included() const { return included_.data(); }
  int includedCount() const { return used_; }
  const nav::NavState& solution(int i) const { return nav_[idx(i)]; }
  const Vector9d& estimate(int i) const { return xhat_[idx(i)]; }
  const PendingFix& pendingFix() const { return pending_; }

 private:
  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }
  void updateIncluded();

  int n_;
  int configured_reference_;
  bool switch_reference_;
  ImaCompensation compensation_;
  FaultDetector faults_;
  std::vector<nav::NavState> nav_;
  std::vector<Vector9d> xhat_;    // layer-1 estimates (0 for the reference)
  std::vector<Vector9d> metric_;  // H X hat for test 3
  std::vector<double> nis_;
  std::vector<ImuHealth> health_;
  std::array<bool, kMaxImus> local_ok_{};
  std::array<bool, kMaxImus> included_{};
  PendingFix pending_;
  int used_ = 0;
};

}  // namespace imanav::fusion

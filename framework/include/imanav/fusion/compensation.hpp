#pragma once
// Layer 2, the IMA compensation fusion layer (sec. II.C), eqs. (21)-(23).
//
//  eq. (21) offset():  dY = mean over the included IMUs i (all S+1, the
//           reference too) of (Y_IMU_i - Y_GPS), velocity and position;
//  eq. (22) fuse():    Y_IMA hat from the solutions Y_IMU_s and the layer-1
//           relative error estimates X_s hat (misprinted indices fixed:
//           the s-th term uses X_s hat);
//  eq. (23) compensated(): Y*_IMA = Y_IMA hat - dY.
//
// Eq. (22) modes:
//  kAsPrinted: mean over s != reference of (Y_s - X_s). With X_s the error
//             relative to the reference, every term is the reference
//             solution again (plus filter noise): the array does not average.
//  kCentroid: the array centroid, the mean of all included solutions
//             (reference included, X_ref = 0) rebuilt from the reference and
//             the filtered relative errors: Y_ref - (-mean_i X_i). This is
//             what averaging S+1 independent IMUs means.
// Offset modes (how dY enters, docs/paper-mapping.md):
//  kHoldRaw:  dY is refreshed at every GNSS epoch and held in between
//             (eq. 23 literally, faithful);
//  kFeedback: dY of eq. (21) is only reported; the compensation is the joint
//             filter's estimate fed back into every IMU (closed loop), so the
//             layer's output Y*_IMA equals Y_IMA hat.
#include <memory>
#include <vector>

#include "imanav/fusion/nav_difference.hpp"

namespace imanav::fusion {

enum class Eq22Mode { kAsPrinted, kCentroid };
enum class OffsetMode { kHoldRaw, kFeedback };

struct CompensationConfig {
  Eq22Mode eq22 = Eq22Mode::kCentroid;
  OffsetMode offset = OffsetMode::kFeedback;
};

class ImaCompensation {
 public:
  ImaCompensation(int imu_count, int reference, const CompensationConfig& config);

  const CompensationConfig& config() const { return config_; }
  int reference() const { return ref_; }
  // After the reference IMU was isolated (fault_detector.hpp).
  void setReference(int reference) { ref_ = reference; }

  // eq. (22). nav[i] and xhat[i] for every IMU (xhat[reference] ignored,
  // taken as 0); included[i] selects the IMUs in the mean.
  const nav::NavState& fuse(const nav::NavState* nav, const Vector9d* xhat, const bool* included);

  // eq. (21) at a GNSS epoch (velocity and position of gps).
  const Vector6d& updateOffset(const nav::NavState* nav, const bool* included, const nav::NavState& gps);

  // Forget the held offset (closed-loop feedback made it zero).
  void clearOffset() { applied_.setZero(); }

  // eq. (23) with the offset as configured (held raw dY, or zero in feedback mode).
  nav::NavState compensated() const;

  const nav::NavState& fused() const { return fused_; }
  const Vector6d& rawOffset() const { return raw_; }       // last eq. (21) value
  const Vector6d& appliedOffset() const { return applied_; }  // dY used in eq. (23)

 private:
  int n_;
  int ref_;
  CompensationConfig config_;
  std::vector<nav::NavState> corrected_;  // Y_i - X_i, sized once
  std::unique_ptr<bool[]> use_;           // scratch, sized once
  nav::NavState fused_;
  Vector6d raw_ = Vector6d::Zero();
  Vector6d applied_ = Vector6d::Zero();
};

}  // namespace imanav::fusion

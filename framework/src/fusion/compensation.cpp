#include "imanav/fusion/compensation.hpp"

#include <stdexcept>

namespace imanav::fusion {

ImaCompensation::ImaCompensation(int imu_count, int reference, const CompensationConfig& config)
    : n_(imu_count),
      ref_(reference),
      config_(config),
      corrected_(static_cast<std::size_t>(imu_count)),
      use_(new bool[static_cast<std::size_t>(imu_count)]) {
  if (imu_count < 2 || reference < 0 || reference >= imu_count)
    throw std::invalid_argument("ImaCompensation: need >= 2 IMUs and a valid reference");
}

const nav::NavState& ImaCompensation::fuse(const nav::NavState* nav, const Vector9d* xhat, const bool* included) {
  // eq. (22) terms Y_i - X_i hat (the s-th term uses X_s hat).
  Vector9d mean_x = Vector9d::Zero();
  int count = 0;
  for (int i = 0; i < n_; ++i) {
    const bool printed_skip = config_.eq22 == Eq22Mode::kAsPrinted && i == ref_;
    use_[i] = included[i] && !printed_skip;
    if (!use_[i]) continue;
    const Vector9d x = i == ref_ ? Vector9d::Zero() : xhat[i];
    corrected_[static_cast<std::size_t>(i)] = correctNav(nav[i], x);
    mean_x += x;
    ++count;
  }
  if (count == 0) {  // nothing left in the mean: fall back to the reference solution
    fused_ = nav[ref_];
    return fused_;
  }
  fused_ = meanState(corrected_.data(), use_.get(), n_);
  // kCentroid: every corrected term is the reference solution; shift it by
  // the mean relative error to the centroid of the included solutions.
  if (config_.eq22 == Eq22Mode::kCentroid) fused_ = correctNav(fused_, -mean_x / count);
  fused_.t = nav[ref_].t;
  return fused_;
}

const Vector6d& ImaCompensation::updateOffset(const nav::NavState* nav, const bool* included, const nav::NavState& gps) {
  // eq. (21): mean over the included IMUs (all S+1) of Y_IMU_i - Y_GPS.
  Vector6d sum = Vector6d::Zero();
  int count = 0;
  for (int i = 0; i < n_; ++i) {
    if (!included[i]) continue;
    sum += translational(errorState(nav[i], gps));
    ++count;
  }
  raw_ = count > 0 ? Vector6d(sum / count) : Vector6d::Zero();
  if (config_.offset == OffsetMode::kHoldRaw) applied_ = raw_;
  return raw_;
}

nav::NavState ImaCompensation::compensated() const {
  return correctNav6(fused_, applied_);  // eq. (23)
}

}  // namespace imanav::fusion

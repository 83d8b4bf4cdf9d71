#include "imanav/fusion/compensation_layer.hpp"

#include <cstdio>
#include <stdexcept>

namespace imanav::fusion {
namespace {

const CompensationLayerConfig& checked(const CompensationLayerConfig& c) {
  if (c.imu_count < 2 || c.imu_count > kMaxImus)
    throw std::invalid_argument("CompensationLayer: imu_count must be in [2, 64]");
  if (c.reference_imu < 0 || c.reference_imu >= c.imu_count)
    throw std::invalid_argument("CompensationLayer: reference_imu out of range");
  return c;
}

}  // namespace

CompensationLayer::CompensationLayer(const CompensationLayerConfig& config)
    : n_(checked(config).imu_count),
      configured_reference_(config.reference_imu),
      switch_reference_(config.switch_reference),
      compensation_(config.imu_count, config.reference_imu, config.compensation),
      faults_(config.imu_count, config.fault),
      nav_(idx(n_)),
      xhat_(idx(n_), Vector9d::Zero()),
      metric_(idx(n_), Vector9d::Zero()),
      nis_(idx(n_), 0.0),
      health_(idx(n_)) {
  reset();
}

void CompensationLayer::reset() {
  compensation_.setReference(configured_reference_);
  std::fill(health_.begin(), health_.end(), ImuHealth{});
  for (int i = 0; i < n_; ++i) {
    xhat_[idx(i)].setZero();
    metric_[idx(i)].setZero();
    nis_[idx(i)] = 0.0;
    local_ok_[idx(i)] = false;
  }
  faults_.clearWindows();
  compensation_.clearOffset();
  pending_.clear();
  updateIncluded();
}

void CompensationLayer::setLocal(int i, bool ok, const Vector9d& xhat, double nis) {
  local_ok_[idx(i)] = ok;
  if (ok) xhat_[idx(i)] = xhat;
  nis_[idx(i)] = nis;
}

bool CompensationLayer::assessLocalUpdates(Timestamp t) {
  const int ref = reference();
  const Eigen::Vector3d& ref_llh = nav_[idx(ref)].llh;
  for (int i = 0; i < n_; ++i) {
    if (i == ref || !health_[idx(i)].included || !local_ok_[idx(i)]) continue;
    metric_[idx(i)] = metricError(xhat_[idx(i)], ref_llh);
  }
  return faults_.assessLocalUpdates(ref, local_ok_.data(), nis_.data(), t, health_);
}

int CompensationLayer::checkArray(Timestamp t) {
  metric_[idx(reference())].setZero();
  const int excluded = faults_.checkArray(metric_.data(), t, health_);
  updateIncluded();
  return excluded;
}

bool CompensationLayer::exclude(int i, ExclusionReason reason, Timestamp t, const char* detail) {
  const bool done = faults_.exclude(i, reason, t, detail, health_);
  updateIncluded();
  return done;
}

void CompensationLayer::markLost(int i, Timestamp t, const char* detail) {
  ImuHealth& h = health_[idx(i)];
  h.included = false;
  h.reason = ExclusionReason::kFilterFailure;
  h.excluded_at = t;
  std::snprintf(h.detail.data(), h.detail.size(), "%s", detail);
  updateIncluded();
}

void CompensationLayer::readmit(int i) {
  health_[idx(i)] = ImuHealth{};
  faults_.clearWindow(i);
  updateIncluded();
}

int CompensationLayer::switchReference() {
  if (!switch_reference_) return -1;
  const int old = reference();
  int best = -1;
  for (int i = 0; i < n_; ++i) {
    const ImuHealth& h = health_[idx(i)];
    if (i == old || !h.included) continue;
    if (best < 0 || h.window_nis_sum < health_[idx(best)].window_nis_sum) best = i;
  }
  if (best < 0) return -1;
  compensation_.setReference(best);
  const nav::NavState& ref = nav_[idx(best)];
  for (int i = 0; i < n_; ++i) {
    xhat_[idx(i)].setZero();
    if (i != best && health_[idx(i)].included) xhat_[idx(i)] = errorState(nav_[idx(i)], ref);
    metric_[idx(i)] = metricError(xhat_[idx(i)], ref.llh);
  }
  faults_.clearWindows();
  return best;
}

void CompensationLayer::recentre(const nav::NavState& fused) {
  for (int i = 0; i < n_; ++i) {
    nav_[idx(i)] = fused;
    xhat_[idx(i)].setZero();
    metric_[idx(i)].setZero();
  }
  compensation_.clearOffset();
  fuse();
}

const nav::NavState& CompensationLayer::fuse() {
  return compensation_.fuse(nav_.data(), xhat_.data(), included_.data());  // eq. (22)
}

bool CompensationLayer::fuseEpoch(Timestamp t) {
  fuse();
  const nav::GnssMeasurement* fix = pending_.takeDue(t);
  if (fix) applyFix(*fix);
  return fix != nullptr;
}

const Vector6d& CompensationLayer::applyFix(const nav::GnssMeasurement& fix) {
  nav::NavState gps = compensation_.fused();
  gps.llh = fixAtEpoch(fix, gps).llh;
  gps.vel_enu = fix.vel_enu;
  return compensation_.updateOffset(nav_.data(), included_.data(), gps);  // eq. (21)
}

void CompensationLayer::updateIncluded() {
  used_ = 0;
  for (int i = 0; i < n_; ++i) {
    included_[idx(i)] = health_[idx(i)].included;
    used_ += included_[idx(i)] ? 1 : 0;
  }
}

}  // namespace imanav::fusion

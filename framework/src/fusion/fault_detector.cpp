#include "imanav/fusion/fault_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "imanav/filters/chi_square.hpp"

namespace imanav::fusion {
namespace {

constexpr int kMaxWindow = 256;

// The median of v[0..n) (v reordered). A small array (an IMU array's
// values) is sorted by insertion, cheaper than the selection below for it;
// both give the same order statistics.
double median(double* v, int n) {
  if (n <= 32) {
    for (int i = 1; i < n; ++i) {
      const double x = v[i];
      int j = i;
      for (; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
      v[j] = x;
    }
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2] + v[n / 2 - 1]);
  }
  std::nth_element(v, v + n / 2, v + n);
  const double hi = v[n / 2];
  if (n % 2) return hi;
  return 0.5 * (hi + *std::max_element(v, v + n / 2));
}

}  // namespace

FaultDetector::FaultDetector(int imu_count, const FaultConfig& config)
    : config_(config),
      imu_count_(imu_count),
      ring_(static_cast<std::size_t>(imu_count * std::max(1, config.nis_window)), 0.0),
      ring_pos_(static_cast<std::size_t>(imu_count), 0),
      ring_fill_(static_cast<std::size_t>(imu_count), 0),
      ring_sum_(static_cast<std::size_t>(imu_count), 0.0),
      scratch_(static_cast<std::size_t>(imu_count * 3), 0.0),
      nis_failed_(static_cast<std::size_t>(imu_count), 0),
      reasons_(static_cast<std::size_t>(imu_count)) {
  if (config.nis_window < 1 || config.nis_window > kMaxWindow)
    throw std::invalid_argument("FaultConfig: nis_window must be in [1, 256]");
  if (!(config.gate_probability > 0.0 && config.gate_probability < 1.0))
    throw std::invalid_argument("FaultConfig: gate_probability must be in (0, 1)");
  window_threshold_ = filters::chiSquareQuantile(config.gate_probability, 9.0 * config.nis_window);
}

int FaultDetector::includedCount(const std::vector<ImuHealth>& health) const {
  int n = 0;
  for (const ImuHealth& h : health) n += h.included ? 1 : 0;
  return n;
}

bool FaultDetector::exclude(int i, ExclusionReason reason, Timestamp t, const char* detail,
                            std::vector<ImuHealth>& health) {
  ImuHealth& h = health[static_cast<std::size_t>(i)];
  if (!h.included || !config_.enabled) return false;
  if (includedCount(health) <= config_.min_included) return false;
  h.included = false;
  h.reason = reason;
  h.excluded_at = t;
  std::snprintf(h.detail.data(), h.detail.size(), "%s", detail);
  return true;
}

bool FaultDetector::assessLocalUpdates(int reference, const bool* ok, const double* nis, Timestamp t,
                                       std::vector<ImuHealth>& health) {
  int active = 0, failed = 0;
  for (int i = 0; i < imu_count_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    nis_failed_[k] = 0;
    if (i == reference || !health[k].included) continue;
    ++active;
    if (!ok[i]) {
      exclude(i, ExclusionReason::kFilterFailure, t, "local filter failed (NaN, non-PD or numerical)", health);
      continue;
    }
    nis_failed_[k] = nisWindowFailed(i, nis[i], health, reasons_[k]) ? 1 : 0;
    failed += nis_failed_[k];
  }
  if (failed == 0) return false;
  // Elevated: the window sum is past half-way from its expectation to the
  // threshold. If most local filters are elevated when one fails, their
  // common element, the reference, is at fault.
  int elevated = 0;
  const double expected = 9.0 * config_.nis_window;
  for (int i = 0; i < imu_count_; ++i) {
    const ImuHealth& h = health[static_cast<std::size_t>(i)];
    if (i != reference && h.included && h.window_nis_sum > 0.5 * (expected + h.window_threshold)) ++elevated;
  }
  if (elevated >= 2 && 2 * elevated > active) {
    char detail[kReasonSize];
    std::snprintf(detail, sizeof detail, "NIS windows of %d of %d local filters elevated together: reference at fault",
                  elevated, active);
    return exclude(reference, ExclusionReason::kInnovationOutOfGate, t, detail, health);
  }
  for (int i = 0; i < imu_count_; ++i)
    if (nis_failed_[static_cast<std::size_t>(i)])
      exclude(i, ExclusionReason::kInnovationOutOfGate, t, reasons_[static_cast<std::size_t>(i)].data(), health);
  return false;
}

bool FaultDetector::nisWindowFailed(int i, double nis, std::vector<ImuHealth>& health, Reason& detail) {
  ImuHealth& h = health[static_cast<std::size_t>(i)];
  if (!h.included || !config_.enabled) return false;
  const std::size_t base = static_cast<std::size_t>(i * config_.nis_window);
  int& pos = ring_pos_[static_cast<std::size_t>(i)];
  int& fill = ring_fill_[static_cast<std::size_t>(i)];
  double& sum = ring_sum_[static_cast<std::size_t>(i)];
  sum += nis - ring_[base + static_cast<std::size_t>(pos)];
  ring_[base + static_cast<std::size_t>(pos)] = nis;
  pos = (pos + 1) % config_.nis_window;
  fill = std::min(fill + 1, config_.nis_window);
  h.last_nis = nis;
  h.window_nis_sum = sum;
  h.window_threshold = window_threshold_;
  if (fill < config_.nis_window || sum <= window_threshold_) return false;
  std::snprintf(detail.data(), detail.size(), "NIS sum %.1f over %d updates > chi2(%d) quantile %.1f", sum,
                config_.nis_window, 9 * config_.nis_window, window_threshold_);
  return true;
}

int FaultDetector::checkArray(const Vector9d* metric, Timestamp t, std::vector<ImuHealth>& health) {
  if (!config_.enabled) return -1;
  const int n_inc = includedCount(health);
  if (n_inc <= std::max(2, config_.min_included)) return -1;
  // Component-wise median of the included IMUs' metric relative errors.
  Vector9d med;
  double* v = scratch_.data();
  for (int k = 0; k < 9; ++k) {
    int m = 0;
    for (int i = 0; i < imu_count_; ++i)
      if (health[static_cast<std::size_t>(i)].included) v[m++] = metric[i](k);
    med(k) = median(v, m);
  }
  // Deviation norms per group (attitude, velocity, position) and their medians.
  const double abs_threshold[3] = {config_.attitude_threshold, config_.velocity_threshold,
                                   config_.position_threshold};
  double spread[3];
  for (int g = 0; g < 3; ++g) {
    int m = 0;
    for (int i = 0; i < imu_count_; ++i)
      if (health[static_cast<std::size_t>(i)].included) v[m++] = (metric[i].segment<3>(3 * g) - med.segment<3>(3 * g)).norm();
    spread[g] = median(v, m);
  }
  int worst = -1;
  double worst_ratio = 1.0;
  int worst_group = 0;
  for (int i = 0; i < imu_count_; ++i) {
    ImuHealth& h = health[static_cast<std::size_t>(i)];
    if (!h.included) continue;
    double ratio = 0.0;
    int group = 0;
    for (int g = 0; g < 3; ++g) {
      const double thr = std::max(abs_threshold[g], config_.spread_factor * spread[g]);
      const double r = (metric[i].segment<3>(3 * g) - med.segment<3>(3 * g)).norm() / thr;
      if (r > ratio) {
        ratio = r;
        group = g;
      }
    }
    h.deviation_ratio = ratio;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = i;
      worst_group = group;
    }
  }
  if (worst < 0) return -1;
  static constexpr const char* kGroup[3] = {"attitude", "velocity", "position"};
  char detail[kReasonSize];
  std::snprintf(detail, sizeof detail, "%s relative error %.3g x its threshold from the array median",
                kGroup[worst_group], worst_ratio);
  return exclude(worst, ExclusionReason::kRelativeErrorThreshold, t, detail, health) ? worst : -1;
}

void FaultDetector::clearWindows() {
  for (int i = 0; i < imu_count_; ++i) clearWindow(i);
}

void FaultDetector::clearWindow(int i) {
  const std::size_t k = static_cast<std::size_t>(i);
  const auto base = ring_.begin() + static_cast<std::ptrdiff_t>(k * static_cast<std::size_t>(config_.nis_window));
  std::fill(base, base + config_.nis_window, 0.0);
  ring_pos_[k] = 0;
  ring_fill_[k] = 0;
  ring_sum_[k] = 0.0;
}

}  // namespace imanav::fusion

#pragma once
// Faulty-IMU detection and isolation (the paper's future work, sec. IV):
// decides, per IMU, whether it stays in the array mean of eq. (22). Tests:
//  1. local filter failure: status not ok (NaN, non-PD, numerical) or a
//     failed mechanization -> excluded at once;
//  2. innovation consistency: the sum of the local filter's NIS over the last
//     `nis_window` updates above the chi-square quantile (gate_probability,
//     9 * window degrees of freedom) -> "innovation consistently out of gate";
//     if it fails for most local filters at once the common element, the
//     reference IMU, is the faulty one (the engine then switches reference);
//  3. relative error: the metric relative error estimate H X_s (reference:
//     X = 0) deviates from the component-wise median over the included IMUs
//     by more than max(absolute threshold, spread_factor * median deviation)
//     in attitude, velocity or horizontal+vertical position.
// Exclusions are latched. At least `min_included` IMUs are always kept.
#include <vector>

#include "imanav/fusion/decisions.hpp"
#include "imanav/fusion/nav_difference.hpp"

namespace imanav::fusion {

struct FaultConfig {
  bool enabled = true;
  int nis_window = 50;              // updates (<= 256)
  double gate_probability = 0.99999;
  double attitude_threshold = 3.5e-3;  // rad (0.2 deg)
  double velocity_threshold = 1.0;     // m/s
  double position_threshold = 10.0;    // m
  double spread_factor = 8.0;
  int min_included = 2;
};

class FaultDetector {
 public:
  FaultDetector(int imu_count, const FaultConfig& config);

  const FaultConfig& config() const { return config_; }

  // Test 2 for IMU i after its local update: adds nis to its window and
  // returns true if the window sum exceeds the threshold (no exclusion: the
  // engine decides whether IMU i or the reference, common to every local
  // filter, is at fault). Writes the reason into `detail`.
  bool nisWindowFailed(int i, double nis, std::vector<ImuHealth>& health, Reason& detail);
  // Tests 1-2 for the local updates of one epoch. For every included IMU
  // i != reference: ok[i] (its local filter succeeded with a finite NIS) and
  // nis[i]. Excludes the IMUs whose filter failed and those whose NIS window
  // failed, unless the windows of most local filters are elevated together:
  // then the common element, the reference, is excluded instead and true is
  // returned (the caller switches the reference).
  bool assessLocalUpdates(int reference, const bool* ok, const double* nis, Timestamp t,
                          std::vector<ImuHealth>& health);
  // Exclusion for a reason found elsewhere (e.g. mechanization failure).
  bool exclude(int i, ExclusionReason reason, Timestamp t, const char* detail, std::vector<ImuHealth>& health);
  // Test 3 over all included IMUs; metric[i] = H X_i (zero for the reference).
  // Excludes at most the single worst IMU per call; returns its index or -1.
  int checkArray(const Vector9d* metric, Timestamp t, std::vector<ImuHealth>& health);

  // Clears the NIS windows (after a closed-loop reset of the local filters
  // the innovation sequence restarts).
  void clearWindows();
  // Clears IMU i's NIS window: a local filter that starts again (a restarted
  // process) is judged on its own innovations only, once it has a full window.
  void clearWindow(int i);

 private:
  int includedCount(const std::vector<ImuHealth>& health) const;

  FaultConfig config_;
  int imu_count_;
  double window_threshold_;
  std::vector<double> ring_;     // imu_count * nis_window
  std::vector<int> ring_pos_;    // per IMU
  std::vector<int> ring_fill_;
  std::vector<double> ring_sum_;
  std::vector<double> scratch_;  // median work space, sized once
  std::vector<char> nis_failed_; // per IMU, assessLocalUpdates
  std::vector<Reason> reasons_;  // per IMU, assessLocalUpdates
};

}  // namespace imanav::fusion

#pragma once
// Fixed-maximum-size Eigen types of the estimator library. Every vector and
// matrix keeps its storage inline (no heap), sized for the largest state and
// measurement the library supports; the run-time size is any value up to it.
#include <Eigen/Core>

namespace imanav::filters {

inline constexpr int kMaxState = 21;  // the 21-state GNSS/INS (nav/error_model.hpp)
inline constexpr int kMaxMeas = 9;

using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxState, 1>;
using StateMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxState, kMaxState>;
using MeasVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeas, 1>;
using MeasMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeas, kMaxMeas>;
// Measurement Jacobian H = dh/dx, m x n.
using MeasJacobian =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeas, kMaxState>;
// Kalman gain and state-measurement cross-covariance, n x m.
using GainMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxState, kMaxMeas>;
// A set of sigma points, one per column: states (n x p) and their predicted
// measurements (m x p), p <= 2 kMaxState + 1.
inline constexpr int kMaxSigma = 2 * kMaxState + 1;
using SigmaMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxState, kMaxSigma>;
using MeasSigmaMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeas, kMaxSigma>;

}  // namespace imanav::filters

#pragma once
// Navigation errors of an estimate against truth, and their statistics: the
// error magnitude of the paper's eq. (29) for attitude, velocity and position
// (horizontal separately: the paper leaves height out), RMSE, maximum, final.
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "imanav/nav/types.hpp"

namespace imanav::nav {

struct NavError {
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();  // rad, phi (ENU), attitudeError()
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, ENU
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, ENU at the true position
};

// est - truth. Position difference in local ENU metres:
// dE = dlambda (R_N + h) cos L, dN = dL (R_M + h), dU = dh.
NavError navError(const NavState& estimate, const NavState& truth);

// One error channel's running statistics: sum of squares, max, last.
struct ErrorChannelStats {
  std::uint64_t count = 0;
  double sum_sq = 0;
  double max = 0;
  double last = 0;

  void add(double magnitude);
  std::optional<double> rmse() const;
};

// Statistics of eq. (29) magnitudes over a run.
struct NavErrorStats {
  ErrorChannelStats attitude, velocity, position, horizontal;
  // has_velocity false: the velocity channel is left out (a reference without velocity).
  void add(const NavError& e, bool has_attitude, bool has_velocity = true);
};

}  // namespace imanav::nav

#pragma once
// Geodetic (latitude, longitude, ellipsoidal height) <-> ECEF conversions on
// WGS-84 and the ECEF -> ENU rotation. Not on any hot path.
#include <Eigen/Core>

namespace imanav::nav {

// llh = [lat rad, lon rad, h m] -> ECEF [m].
Eigen::Vector3d llhToEcef(const Eigen::Vector3d& llh);

// ECEF [m] -> llh (iterative, converged to < 1e-12 rad / 1e-6 m for
// |h| < 1e6 m; exact at the poles).
Eigen::Vector3d ecefToLlh(const Eigen::Vector3d& ecef);

// C_e^n: rotates ECEF vectors into the ENU frame at (lat, lon).
Eigen::Matrix3d rotationEcefToEnu(double lat, double lon);

// The covariance of a geodetic difference [dL, dlambda, dh] (rad^2, rad m,
// m^2) at llh as the covariance of its ENU metres (llhDeltaToEnu of
// earth.hpp, exact radii): J P J^T, J = d[E N U] / d[L lambda h].
Eigen::Matrix3d llhCovarianceToEnu(const Eigen::Vector3d& llh, const Eigen::Matrix3d& p_llh);

}  // namespace imanav::nav

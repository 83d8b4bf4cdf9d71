#pragma once
// Error-state algebra shared by the three layers (docs/fusion.md).
// Convention of eq. (2) (docs/frames.md): an error is "estimate minus
// reference", X = [phi, dV, dL, dlambda, dh] with q_ref = exp(phi) q_est.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/nav/error_model.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::fusion {

using nav::Matrix6d;
using nav::Matrix9d;
using nav::Vector6d;
using nav::Vector9d;

// est minus ref: phi = attitudeError(est, ref), dV = V_est - V_ref,
// [dL, dlambda, dh] = llh_est - llh_ref (longitude difference wrapped).
Vector9d errorState(const nav::NavState& est, const nav::NavState& ref);

// Removes an error estimate x from est (Strapdown::applyCorrection rule):
// q <- exp(phi) q, V <- V - dV, llh <- llh - dpos. Time is kept.
nav::NavState correctNav(const nav::NavState& est, const Vector9d& x);

// Same with the 6-state error [dV, dL, dlambda, dh] of eq. (24); attitude kept.
nav::NavState correctNav6(const nav::NavState& est, const Vector6d& x);

// Velocity/position part of a 9-state error.
inline Vector6d translational(const Vector9d& x) { return x.tail<6>(); }

// Metric form of an error at llh: H x with H of eq. (7) (exact radii plus h),
// rows [phi (rad), dV (m/s), north, east, up (m)].
Vector9d metricError(const Vector9d& x, const Eigen::Vector3d& llh);

// Arithmetic mean of n navigation states (velocity, position relative to the
// first state, attitude as the mean rotation vector relative to the first).
// Only entries with use[i] true count; returns the first used state if none.
nav::NavState meanState(const nav::NavState* states, const bool* use, int n);

}  // namespace imanav::fusion

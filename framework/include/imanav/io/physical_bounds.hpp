#pragma once
// Bounds of what a navigation record can physically hold. A value beyond is
// a corrupt record, not data: the readers refuse it as a DataError at its
// field (or skip it under Policy::Warn), so that one sample of 1e15 rad/s
// cannot drive a mechanization to |v| = 1e129 and an exit status of 0.
// The bounds are wide on purpose (no real sensor reaches them); a tighter
// sensor range belongs to the sensor's own configuration.
namespace imanav::io::bounds {

inline constexpr double kAngularRate = 100.0;     // rad/s per axis (5,700 deg/s)
inline constexpr double kSpecificForce = 2000.0;  // m/s^2 per axis (204 g)
inline constexpr double kSpeed = 1.0e4;           // m/s per axis (GNSS, reference, truth velocity)
inline constexpr double kHeight = 1.0e6;          // m, |ellipsoidal height| (1000 km)
inline constexpr double kSigma = 1.0e6;           // m or m/s, a standard deviation

}  // namespace imanav::io::bounds

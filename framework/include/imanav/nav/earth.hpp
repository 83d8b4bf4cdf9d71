#pragma once
// WGS-84 earth model in the local-level East-North-Up frame n (docs/frames.md):
// radii of curvature, normal gravity, earth rate and transport rate (eq. 4).
// Everything here is inline and allocation-free: it sits on the strapdown and
// error-model hot paths.
#include <Eigen/Core>
#include <cmath>

namespace imanav::nav::wgs84 {

inline constexpr double kA = 6378137.0;                      // semi-major axis R_e [m]
inline constexpr double kF = 1.0 / 298.257223563;            // flattening ("ellipticity" e in eq. 4)
inline constexpr double kB = kA * (1.0 - kF);                // semi-minor axis [m]
inline constexpr double kE2 = kF * (2.0 - kF);               // first eccentricity squared
inline constexpr double kOmegaIe = 7.2921151467e-5;          // earth rotation rate [rad/s]
inline constexpr double kGM = 3.986004418e14;                // [m^3/s^2]
inline constexpr double kGammaEquator = 9.7803253359;        // normal gravity at the equator [m/s^2]
inline constexpr double kGammaPole = 9.8321849378;           // normal gravity at the poles [m/s^2]
inline constexpr double kSomiglianaK = kB * kGammaPole / (kA * kGammaEquator) - 1.0;
inline constexpr double kM = kOmegaIe * kOmegaIe * kA * kA * kB / kGM;

}  // namespace imanav::nav::wgs84

namespace imanav::nav {

// Exact meridian radius of curvature R_M(L) = a(1-e^2)/(1-e^2 sin^2 L)^(3/2).
inline double meridianRadius(double lat) {
  const double s = std::sin(lat);
  const double w = 1.0 - wgs84::kE2 * s * s;
  return wgs84::kA * (1.0 - wgs84::kE2) / (w * std::sqrt(w));
}

// Exact normal (prime-vertical) radius R_N(L) = a/sqrt(1-e^2 sin^2 L).
inline double normalRadius(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * s * s);
}

// The paper's first-order approximations of eq. (4), with e the flattening:
// R_M = R_e(1 - 2e + 3e sin^2 L), R_N = R_e(1 + e sin^2 L). Not used by the
// navigation code (it uses the exact radii above); kept for comparison only.
inline double meridianRadiusPaper(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA * (1.0 - 2.0 * wgs84::kF + 3.0 * wgs84::kF * s * s);
}
inline double normalRadiusPaper(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA * (1.0 + wgs84::kF * s * s);
}

// Normal gravity magnitude: Somigliana closed formula on the ellipsoid plus
// the second-order free-air height correction (WGS-84, NIMA TR8350.2 eq. 4-3).
// NormalGravityProfile holds the latitude terms, for evaluating many heights
// along one vertical (the error model expands its height difference).
struct NormalGravityProfile {
  double g0;        // Somigliana gravity on the ellipsoid
  double k_height;  // 2/a (1 + f + m - 2 f sin^2 L)

  explicit NormalGravityProfile(double lat) : NormalGravityProfile(OfSine{}, std::sin(lat)) {}
  // From sin L, when the caller has it.
  struct OfSine {};
  NormalGravityProfile(OfSine, double sin_lat) {
    const double s2 = sin_lat * sin_lat;
    g0 = wgs84::kGammaEquator * (1.0 + wgs84::kSomiglianaK * s2) / std::sqrt(1.0 - wgs84::kE2 * s2);
    k_height = 2.0 / wgs84::kA * (1.0 + wgs84::kF + wgs84::kM - 2.0 * wgs84::kF * s2);
  }
  double at(double height) const {
    const double a = wgs84::kA;
    return g0 * (1.0 - k_height * height + 3.0 * height * height / (a * a));
  }
};

inline double normalGravity(double lat, double height) { return NormalGravityProfile(lat).at(height); }

// d g / d h of normalGravity (latitude held fixed).
inline double normalGravityHeightDerivative(double lat, double height) {
  const double s2 = std::sin(lat) * std::sin(lat);
  const double g0 = wgs84::kGammaEquator * (1.0 + wgs84::kSomiglianaK * s2) / std::sqrt(1.0 - wgs84::kE2 * s2);
  const double a = wgs84::kA;
  return g0 * (-2.0 / a * (1.0 + wgs84::kF + wgs84::kM - 2.0 * wgs84::kF * s2) + 6.0 * height / (a * a));
}

// Gravity vector in ENU: g^n = [0, 0, -g].
inline Eigen::Vector3d gravityEnu(double lat, double height) { return {0.0, 0.0, -normalGravity(lat, height)}; }

// omega_ie^n = [0, w_ie cos L, w_ie sin L] (eq. 4).
inline Eigen::Vector3d earthRateEnu(double lat) {
  return {0.0, wgs84::kOmegaIe * std::cos(lat), wgs84::kOmegaIe * std::sin(lat)};
}

// omega_en^n = [-V_N/(R_M+h), V_E/(R_N+h), V_E tan L/(R_N+h)] (eq. 4), exact radii.
inline Eigen::Vector3d transportRateEnu(const Eigen::Vector3d& llh, const Eigen::Vector3d& vel_enu) {
  const double rm = meridianRadius(llh.x()) + llh.z();
  const double rn = normalRadius(llh.x()) + llh.z();
  return {-vel_enu.y() / rm, vel_enu.x() / rn, vel_enu.x() * std::tan(llh.x()) / rn};
}

// Rate of geodetic position: d/dt [L, lambda, h] = [V_N/(R_M+h), V_E/((R_N+h)cos L), V_U].
inline Eigen::Vector3d llhRate(const Eigen::Vector3d& llh, const Eigen::Vector3d& vel_enu) {
  const double rm = meridianRadius(llh.x()) + llh.z();
  const double rn = normalRadius(llh.x()) + llh.z();
  return {vel_enu.y() / rm, vel_enu.x() / (rn * std::cos(llh.x())), vel_enu.z()};
}

// The latitude terms the functions above share at one point [L, lambda, h]:
// sin L, cos L and the radii plus height, computed once (the same values as
// the single functions give; the mechanization and the error model evaluate
// several of them at every point).
struct EarthTerms {
  double lat, height, sin_lat, cos_lat;
  double meridian, normal;  // R_M(L), R_N(L)
  double rm, rn;            // R_M(L) + h, R_N(L) + h

  explicit EarthTerms(const Eigen::Vector3d& llh)
      : lat(llh.x()), height(llh.z()), sin_lat(std::sin(llh.x())), cos_lat(std::cos(llh.x())) {
    const double w = 1.0 - wgs84::kE2 * sin_lat * sin_lat;
    meridian = wgs84::kA * (1.0 - wgs84::kE2) / (w * std::sqrt(w));
    normal = wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * sin_lat * sin_lat);
    rm = meridian + height;
    rn = normal + height;
  }
  Eigen::Vector3d earthRate() const { return {0.0, wgs84::kOmegaIe * cos_lat, wgs84::kOmegaIe * sin_lat}; }
  Eigen::Vector3d transportRate(const Eigen::Vector3d& vel_enu) const {
    return {-vel_enu.y() / rm, vel_enu.x() / rn, vel_enu.x() * std::tan(lat) / rn};
  }
  Eigen::Vector3d gravity() const {
    return {0.0, 0.0, -NormalGravityProfile(NormalGravityProfile::OfSine{}, sin_lat).at(height)};
  }
  Eigen::Vector3d llhRate(const Eigen::Vector3d& vel_enu) const {
    return {vel_enu.y() / rm, vel_enu.x() / (rn * cos_lat), vel_enu.z()};
  }
};

// Converts a small geodetic difference [dL, dlambda, dh] at llh into ENU metres.
inline Eigen::Vector3d llhDeltaToEnu(const Eigen::Vector3d& llh, const Eigen::Vector3d& dllh) {
  const double rm = meridianRadius(llh.x()) + llh.z();
  const double rn = normalRadius(llh.x()) + llh.z();
  return {dllh.y() * rn * std::cos(llh.x()), dllh.x() * rm, dllh.z()};
}

// Inverse of llhDeltaToEnu.
inline Eigen::Vector3d enuToLlhDelta(const Eigen::Vector3d& llh, const Eigen::Vector3d& denu) {
  const double rm = meridianRadius(llh.x()) + llh.z();
  const double rn = normalRadius(llh.x()) + llh.z();
  return {denu.y() / rm, denu.x() / (rn * std::cos(llh.x())), denu.z()};
}

}  // namespace imanav::nav

#include "imanav/nodes/initial_state_params.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "imanav/base/config_error.hpp"

namespace imanav::nodes {
namespace {

const std::vector<double>& triple(const ParamSet& p, const std::string& name) {
  const std::vector<double>& v = p.reals(name);
  if (v.size() != 3) {
    throw ConfigError(p.where(name), "parameter '" + name + "' needs 3 values, got " + std::to_string(v.size()),
                      name == "initial_attitude" || name == "initial_attitude_sigma" ? "write [roll, pitch, yaw]"
                                                                                      : "write [x, y, z] in nav_frame");
  }
  return v;
}

bool ned(const ParamSet& p) { return p.text("nav_frame") == "ned"; }

}  // namespace

void declareInitialStateParams(ParamSchema& s) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  s.text("nav_frame").def(std::string("enu")).oneOf({"enu", "ned"})
      .help("frame of initial_velocity and initial_position_sigma: enu (E N U) or ned (N E D)");
  s.real("initial_latitude").si("rad").in(-kHalfPi, kHalfPi).help("initial latitude (e.g. \"30.52 deg\"); unset: not given");
  s.real("initial_longitude").si("rad").in(-2 * std::numbers::pi, 2 * std::numbers::pi).help("initial longitude");
  s.real("initial_height").si("m").in(-1e4, 1e5).help("initial ellipsoidal height");
  s.reals("initial_velocity").si("m/s").in(-1e4, 1e4).help("initial velocity in nav_frame; unset: at rest");
  s.reals("initial_attitude").si("rad").in(-2 * std::numbers::pi, 2 * std::numbers::pi)
      .help("initial [roll, pitch, yaw], yaw clockwise from north (same numbers in ENU/RFU and NED/FRD)");
  s.reals("initial_position_sigma").si("m").in(0, 1e6).help("1 sigma of the initial position in nav_frame; unset: the filter preset");
  s.reals("initial_attitude_sigma").si("rad").in(0, std::numbers::pi).help("1 sigma of [roll, pitch, yaw]; unset: the filter preset");
}

nav::EulerAngles eulerParam(const ParamSet& p, const std::string& name) {
  const auto& v = triple(p, name);
  nav::EulerAngles e;
  e.roll = v[0];
  e.pitch = v[1];
  e.yaw = v[2];
  if (!(std::abs(e.pitch) <= std::numbers::pi / 2)) {
    throw ConfigError(p.where(name), "parameter '" + name + "': pitch must be within +-90 deg");
  }
  return e;
}

Eigen::Vector3d navFrameVector(const ParamSet& p, const std::string& name, const Eigen::Vector3d& fallback) {
  if (!p.has(name)) return fallback;
  const auto& v = triple(p, name);
  return ned(p) ? Eigen::Vector3d(v[1], v[0], -v[2]) : Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d enuSigmaParam(const ParamSet& p, const std::string& name, const Eigen::Vector3d& fallback) {
  if (!p.has(name)) return fallback;
  const auto& v = triple(p, name);
  return ned(p) ? Eigen::Vector3d(v[1], v[0], v[2]) : Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d eulerSigmaParam(const ParamSet& p, const std::string& name, const Eigen::Vector3d& fallback) {
  if (!p.has(name)) return fallback;
  const auto& v = triple(p, name);
  const double tilt = std::max(v[0], v[1]);
  return Eigen::Vector3d(tilt, tilt, v[2]);
}

}  // namespace imanav::nodes

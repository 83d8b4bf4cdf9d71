#include "imanav/nodes/initial_state_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "imanav/base/config_error.hpp"
#include "imanav/nodes/decision_reporter.hpp"

namespace imanav::nodes {
namespace {

const std::vector<double>& triple(const ParamSet& p, const std::string& name) {
  return threeValues(p, name,
                     name == "initial_attitude" || name == "initial_attitude_sigma" ? "write [roll, pitch, yaw]"
                                                                                      : "write [x, y, z] in nav_frame");
}

bool ned(const ParamSet& p) { return p.text("nav_frame") == "ned"; }

}  // namespace

const std::vector<double>& threeValues(const ParamSet& p, const std::string& name, const std::string& hint) {
  const std::vector<double>& v = p.reals(name);
  if (v.size() != 3)
    throw ConfigError(p.where(name), "parameter '" + name + "' needs 3 values, got " + std::to_string(v.size()), hint);
  return v;
}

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

void declareInitializationParams(ParamSchema& s) {
  s.text("initialization").def(std::string("auto")).oneOf({"auto", "input", "config", "align"})
      .help("initial state: the init input | the initial_* parameters | alignment from the data (docs/fusion.md); "
            "auto: input if connected, else config if initial_latitude is given, else align");
  declareInitialStateParams(s);
  s.real("alignment_speed").si("m/s").def(3.0).in(0.5, 100).help("align: GNSS horizontal speed at which the heading is taken from the track");
  s.flag("alignment_gyro_bias").def(true).help("align: estimate the gyro bias on the static start and remove it from every sample");
}

Initialization initialization(const NodeContext& ctx, const fusion::GnssInsConfig& filter) {
  const auto& p = ctx.params;
  const bool connected = ctx.inputConnections("init") > 0;
  const bool given = p.has("initial_latitude") || p.has("initial_longitude") || p.has("initial_height");
  Initialization out;
  out.mode = p.text("initialization");
  if (out.mode == "auto") out.mode = connected ? "input" : given ? "config" : "align";
  if (out.mode == "input" && !connected) {
    throw ConfigError(p.where("initialization"), "node '" + ctx.id + "': initialization 'input' needs its init input connected",
                      "connect e.g. sim.truth -> " + ctx.id + ".init, or set initialization: config (initial_latitude, ...) or align");
  }
  if (out.mode != "input" && connected) {
    throw ConfigError(p.where("initialization"), "node '" + ctx.id + "': init is connected but initialization is '" + out.mode + "'",
                      "remove the connection into " + ctx.id + ".init or set initialization: input");
  }
  if (out.mode == "config") {
    for (const char* key : {"initial_latitude", "initial_longitude", "initial_height", "initial_attitude"}) {
      if (!p.has(key)) {
        throw ConfigError(ctx.location, "node '" + ctx.id + "': initialization 'config' needs " + key,
                          "give initial_latitude, initial_longitude, initial_height, initial_attitude [roll, pitch, yaw] "
                          "and optionally initial_velocity (in nav_frame)");
      }
    }
    nav::NavState x;
    x.llh = Eigen::Vector3d(p.real("initial_latitude"), p.real("initial_longitude"), p.real("initial_height"));
    x.q_nb = nav::quatFromEuler(eulerParam(p, "initial_attitude"));
    x.vel_enu = navFrameVector(p, "initial_velocity", Eigen::Vector3d::Zero());
    out.state = x;
    out.sigma = fusion::InitialUncertainty{eulerSigmaParam(p, "initial_attitude_sigma", filter.initial_attitude_sigma),
                                           Eigen::Vector3d::Constant(filter.initial_velocity_sigma),
                                           enuSigmaParam(p, "initial_position_sigma", filter.initial_position_sigma)};
  }
  if (out.mode == "align") {
    nav::AlignmentConfig a;
    a.heading_speed = p.real("alignment_speed");
    a.estimate_gyro_bias = p.flag("alignment_gyro_bias");
    out.alignment = a;
  }
  return out;
}

void requireInitialized(bool initialized, const Initialization& how, const char* plugin, const std::string& id,
                        const nav::InitialAlignment* aligner) {
  if (!initialized && how.alignment) {
    char speed[32];
    std::snprintf(speed, sizeof speed, "%g", how.alignment->heading_speed);
    throw std::runtime_error("node '" + id + "' (" + plugin + "): the initial alignment never completed: it needs GNSS "
                             "fixes at a horizontal speed of at least " + speed + " m/s" +
                             (aligner ? "; " + aligner->progress() : std::string()) +
                             " (docs/fusion.md, \"Initialisation without truth\")");
  }
  requireInitialized(initialized, plugin, id);
}

}  // namespace imanav::nodes

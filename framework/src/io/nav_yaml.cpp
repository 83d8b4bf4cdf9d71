#include "imanav/io/nav_yaml.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "imanav/io/yaml_reader.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/trajectory.hpp"

namespace imanav::io {
namespace {

nav::SensorTriadErrors readTriad(const YamlContext& ctx, const YAML::Node& n, const char* bias_unit) {
  nav::SensorTriadErrors t;
  t.scale = ctx.vector3Or(n, "scale", "1", t.scale);
  t.nonorthogonality = ctx.vector3Or(n, "nonorthogonality", "rad", t.nonorthogonality);
  t.misalignment = ctx.vector3Or(n, "misalignment", "rad", t.misalignment);
  t.bias = ctx.vector3Or(n, "bias", bias_unit, t.bias);
  for (int i = 0; i < 3; ++i) {
    if (!(t.scale(i) > 0.0)) ctx.fail(n["scale"], "scale factors K = 1 + dK must be positive");
  }
  return t;
}

nav::TriadNoise readNoise(const YamlContext& ctx, const YAML::Node& n, const char* white_key, const char* white_unit,
                     const char* rate_unit, const char* rw_key, const char* rw_unit, const char* quant_unit) {
  nav::TriadNoise t;
  if (!n) return t;
  if (!n.IsMap()) ctx.fail(n, "expected a map of noise parameters");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key != white_key && key != "bias_instability" && key != "bias_correlation_time" && key != rw_key &&
        key != "quantization" && key != "range") {
      ctx.fail(kv.first, "unknown noise parameter '" + key + "' (expected " + white_key +
                             ", bias_instability, bias_correlation_time, " + rw_key + ", quantization, range)");
    }
  }
  t.white = ctx.quantityOr(n, white_key, white_unit, 0.0);
  t.bias_instability = ctx.quantityOr(n, "bias_instability", rate_unit, 0.0);
  t.bias_correlation_time = ctx.quantityOr(n, "bias_correlation_time", "s", 0.0);
  t.random_walk = ctx.quantityOr(n, rw_key, rw_unit, 0.0);
  t.quantization = ctx.quantityOr(n, "quantization", quant_unit, 0.0);
  t.range = ctx.quantityOr(n, "range", rate_unit, 0.0);
  if (t.bias_instability > 0.0 && !(t.bias_correlation_time > 0.0)) {
    ctx.fail(n, "bias_instability needs a positive bias_correlation_time");
  }
  const double vals[] = {t.white, t.bias_instability, t.random_walk, t.quantization, t.range};
  for (double v : vals) {
    if (v < 0.0) ctx.fail(n, "noise parameters must be non-negative");
  }
  return t;
}

// Keys each type accepts besides type/duration/ramp.
std::vector<std::string> allowedKeys(nav::SegmentType t) {
  switch (t) {
    case nav::SegmentType::kAccelerate:
    case nav::SegmentType::kDecelerate:
      return {"speed_change"};
    case nav::SegmentType::kClimb:
    case nav::SegmentType::kDescend:
      return {"climb_rate"};
    case nav::SegmentType::kTurn:
      return {"heading_change"};
    case nav::SegmentType::kPitch:
      return {"pitch_change", "pitch_pulse"};
    case nav::SegmentType::kRoll:
      return {"roll_change", "roll_pulse"};
    default:
      return {};
  }
}

nav::MotionSegment readSegment(const YamlContext& ctx, const YAML::Node& n) {
  if (!n.IsMap()) ctx.fail(n, "expected a segment map {type: ..., duration: ...}");
  nav::MotionSegment s;
  const YAML::Node type = ctx.require(n, "type");
  bool found = false;
  std::string names;
  for (const auto& [name, t] : nav::kSegmentTypeNames) {
    names += std::string(names.empty() ? "" : ", ") + name;
    if (type.Scalar() == name) {
      s.type = t;
      found = true;
    }
  }
  if (!found) ctx.fail(type, "unknown segment type '" + type.Scalar() + "' (expected one of " + names + ")");
  const std::vector<std::string> allowed = allowedKeys(s.type);
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "type" || key == "duration" || key == "ramp") continue;
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) ctx.fail(kv.first, "parameter '" + key + "' is not valid for a '" + type.Scalar() + "' segment");
  }
  s.duration = ctx.quantity(n, "duration", "s");
  if (!(s.duration > 0.0)) ctx.fail(n["duration"], "duration must be positive");
  s.ramp = ctx.quantityOr(n, "ramp", "s", 0.0);
  s.speed_change = ctx.quantityOr(n, "speed_change", "m/s", 0.0);
  s.climb_rate = ctx.quantityOr(n, "climb_rate", "m/s", 0.0);
  s.heading_change = ctx.quantityOr(n, "heading_change", "rad", 0.0);
  s.pitch_change = ctx.quantityOr(n, "pitch_change", "rad", 0.0);
  s.pitch_pulse = ctx.quantityOr(n, "pitch_pulse", "rad", 0.0);
  s.roll_change = ctx.quantityOr(n, "roll_change", "rad", 0.0);
  s.roll_pulse = ctx.quantityOr(n, "roll_pulse", "rad", 0.0);
  auto requireSign = [&](const char* key, double v, int sign) {
    if (!(v * sign > 0.0)) {
      ctx.fail(n[key] ? n[key] : n, std::string("'") + type.Scalar() + "' needs " + key + (sign > 0 ? " > 0" : " < 0"));
    }
  };
  switch (s.type) {
    case nav::SegmentType::kAccelerate: requireSign("speed_change", s.speed_change, +1); break;
    case nav::SegmentType::kDecelerate: requireSign("speed_change", s.speed_change, -1); break;
    case nav::SegmentType::kClimb: requireSign("climb_rate", s.climb_rate, +1); break;
    case nav::SegmentType::kDescend: requireSign("climb_rate", s.climb_rate, -1); break;
    case nav::SegmentType::kTurn:
      if (s.heading_change == 0.0) ctx.fail(n, "'turn' needs a non-zero heading_change");
      break;
    case nav::SegmentType::kPitch:
      if (s.pitch_change == 0.0 && s.pitch_pulse == 0.0) ctx.fail(n, "'pitch' needs pitch_change or pitch_pulse");
      break;
    case nav::SegmentType::kRoll:
      if (s.roll_change == 0.0 && s.roll_pulse == 0.0) ctx.fail(n, "'roll' needs roll_change or roll_pulse");
      break;
    default: break;
  }
  return s;
}

}  // namespace

nav::ImuArrayCalibration loadImuArrayCalibration(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  nav::ImuArrayCalibration out;
  const YAML::Node imus = ctx.require(root, "imus");
  if (!imus.IsSequence() || imus.size() == 0) ctx.fail(imus, "expected a non-empty sequence of IMUs");
  for (std::size_t j = 0; j < imus.size(); ++j) {
    const YAML::Node n = imus[j];
    if (!n.IsMap()) ctx.fail(n, "expected a map describing one IMU");
    nav::ImuDeterministicErrors e;
    e.accel = readTriad(ctx, ctx.require(n, "accel"), "m/s^2");
    e.gyro = readTriad(ctx, ctx.require(n, "gyro"), "rad/s");
    if (n["rotation_from_reference"]) {
      // Euler angles (eq. 4 convention) of IMU j axes w.r.t. the reference
      // axes: C_j^ref = nav::dcmFromEuler(yaw, pitch, roll), R = (C_j^ref)^T.
      const Eigen::Vector3d ypr = ctx.vector3(n["rotation_from_reference"], "rad");
      e.rotation_from_reference = nav::dcmFromEuler({ypr.x(), ypr.y(), ypr.z()}).transpose();
    }
    out.names.push_back(n["name"] ? n["name"].Scalar() : "IMU" + std::to_string(j));
    out.imus.push_back(e);
  }
  if (root["reference_imu"]) {
    const YAML::Node r = root["reference_imu"];
    out.reference_imu = static_cast<int>(ctx.quantity(r, "1"));
    if (out.reference_imu < 0 || out.reference_imu >= static_cast<int>(out.imus.size())) {
      ctx.fail(r, "reference_imu out of range");
    }
  }
  return out;
}

nav::ImuNoiseModel loadImuNoiseModel(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  if (!root.IsMap()) ctx.fail(root, "expected a map with 'gyro' and 'accel'");
  nav::ImuNoiseModel m;
  m.gyro = readNoise(ctx, root["gyro"], "angle_random_walk", "rad/sqrt(s)", "rad/s", "rate_random_walk",
                     "rad/s/sqrt(s)", "rad");
  m.accel = readNoise(ctx, root["accel"], "velocity_random_walk", "m/s/sqrt(s)", "m/s^2",
                      "acceleration_random_walk", "m/s^2/sqrt(s)", "m/s");
  return m;
}

nav::MotionDefinition loadMotionDefinition(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  if (!root.IsMap()) ctx.fail(root, "expected a map with 'initial' and 'segments'");
  nav::MotionDefinition d;
  d.imu_rate = ctx.quantityOr(root, "imu_rate", "Hz", 100.0);
  if (!(d.imu_rate > 0.0)) ctx.fail(root["imu_rate"], "imu_rate must be positive");
  const YAML::Node init = ctx.require(root, "initial");
  d.initial_llh = Eigen::Vector3d(ctx.quantity(init, "latitude", "rad"), ctx.quantity(init, "longitude", "rad"),
                                  ctx.quantity(init, "height", "m"));
  d.initial_speed = ctx.quantityOr(init, "speed", "m/s", 0.0);
  if (d.initial_speed < 0.0) ctx.fail(init["speed"], "speed must be non-negative");
  d.initial_attitude.yaw = ctx.quantityOr(init, "yaw", "rad", 0.0);
  d.initial_attitude.pitch = ctx.quantityOr(init, "pitch", "rad", 0.0);
  d.initial_attitude.roll = ctx.quantityOr(init, "roll", "rad", 0.0);
  const YAML::Node segs = ctx.require(root, "segments");
  if (!segs.IsSequence() || segs.size() == 0) ctx.fail(segs, "expected a non-empty sequence of segments");
  for (const auto& n : segs) d.segments.push_back(readSegment(ctx, n));
  try {
    nav::TrajectoryGenerator check(d);  // feasibility and IMU-grid checks
  } catch (const nav::MotionError& e) {
    ctx.fail(e.segment() >= 0 ? segs[static_cast<std::size_t>(e.segment())] : root, e.what());
  }
  return d;
}

nav::GnssSimConfig loadGnssSimConfig(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  nav::GnssSimConfig c;
  if (!root || root.IsNull()) return c;
  if (!root.IsMap()) ctx.fail(root, "expected a map of GNSS simulator settings");
  static const char* kKeys[] = {"rate",    "seed",          "position_sigma", "velocity_sigma",
                                "latency", "with_velocity", "outages",        "jumps"};
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (std::none_of(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; })) {
      ctx.fail(kv.first, "unknown GNSS simulator setting '" + key + "'");
    }
  }
  c.rate = ctx.quantityOr(root, "rate", "Hz", c.rate);
  if (!(c.rate > 0.0)) ctx.fail(root["rate"], "rate must be positive");
  if (root["seed"]) {
    try {
      c.seed = root["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      ctx.fail(root["seed"], "seed must be a non-negative integer");
    }
  }
  c.position_sigma_enu = ctx.vector3Or(root, "position_sigma", "m", c.position_sigma_enu);
  c.velocity_sigma_enu = ctx.vector3Or(root, "velocity_sigma", "m/s", c.velocity_sigma_enu);
  if ((c.position_sigma_enu.array() < 0.0).any()) ctx.fail(root["position_sigma"], "sigmas must be non-negative");
  if ((c.velocity_sigma_enu.array() < 0.0).any()) ctx.fail(root["velocity_sigma"], "sigmas must be non-negative");
  c.latency = fromSeconds(ctx.quantityOr(root, "latency", "s", 0.0));
  if (c.latency < 0) ctx.fail(root["latency"], "latency must be non-negative");
  if (root["with_velocity"]) c.with_velocity = root["with_velocity"].as<bool>();
  if (const YAML::Node o = root["outages"]) {
    if (!o.IsSequence()) ctx.fail(o, "expected a sequence of {start, end}");
    for (const auto& n : o) {
      nav::GnssOutage g{fromSeconds(ctx.quantity(n, "start", "s")), fromSeconds(ctx.quantity(n, "end", "s"))};
      if (g.end <= g.start) ctx.fail(n, "outage end must be after its start");
      c.outages.push_back(g);
    }
  }
  if (const YAML::Node j = root["jumps"]) {
    if (!j.IsSequence()) ctx.fail(j, "expected a sequence of {time, offset, duration}");
    for (const auto& n : j) {
      nav::GnssJump g;
      g.time = fromSeconds(ctx.quantity(n, "time", "s"));
      g.offset_enu = ctx.vector3(ctx.require(n, "offset"), "m");
      g.duration = fromSeconds(ctx.quantityOr(n, "duration", "s", 0.0));
      c.jumps.push_back(g);
    }
  }
  return c;
}

}  // namespace imanav::io

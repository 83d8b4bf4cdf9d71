#include "imanav/io/nav_yaml.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include "imanav/base/config_reader.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/trajectory.hpp"

namespace imanav::io {
namespace {

nav::SensorTriadErrors readTriad(const ConfigMap& map, const char* bias_unit) {
  // std: the standard deviations `imanav calibrate` writes beside its estimate (a report, not read).
  map.rejectUnknownKeys({"scale", "nonorthogonality", "misalignment", "bias", "std"});
  nav::SensorTriadErrors t;
  t.scale = map.vector3("scale", "1", t.scale);
  t.nonorthogonality = map.vector3("nonorthogonality", "rad", t.nonorthogonality);
  t.misalignment = map.vector3("misalignment", "rad", t.misalignment);
  t.bias = map.vector3("bias", bias_unit, t.bias);
  for (int i = 0; i < 3; ++i) {
    if (!(t.scale(i) > 0.0)) map.failAtKey("scale", "scale factors K = 1 + dK must be positive");
  }
  return t;
}

nav::TriadNoise readNoise(const ConfigNodePtr& node, const char* what, const char* white_key, const char* white_unit,
                          const char* rate_unit, const char* rw_key, const char* rw_unit, const char* quant_unit) {
  nav::TriadNoise t;
  if (!node) return t;
  const ConfigMap map(node, what);
  map.rejectUnknownKeys({white_key, "bias_instability", "bias_correlation_time", rw_key, "quantization", "range"});
  t.white = map.quantity(white_key, white_unit, 0.0);
  t.bias_instability = map.quantity("bias_instability", rate_unit, 0.0);
  t.bias_correlation_time = map.quantity("bias_correlation_time", "s", 0.0);
  t.random_walk = map.quantity(rw_key, rw_unit, 0.0);
  t.quantization = map.quantity("quantization", quant_unit, 0.0);
  t.range = map.quantity("range", rate_unit, 0.0);
  if (t.bias_instability > 0.0 && !(t.bias_correlation_time > 0.0)) {
    map.fail(nullptr, "bias_instability needs a positive bias_correlation_time");
  }
  const double vals[] = {t.white, t.bias_instability, t.random_walk, t.quantization, t.range};
  for (double v : vals) {
    if (v < 0.0) map.fail(nullptr, "noise parameters must be non-negative");
  }
  return t;
}

// Keys each type accepts besides type/duration/ramp.
std::vector<std::string_view> allowedKeys(nav::SegmentType t) {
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

nav::MotionSegment readSegment(const ConfigNodePtr& node) {
  const ConfigMap map(node, "segment {type: ..., duration: ...}");
  nav::MotionSegment s;
  const std::string type = map.text("type");
  bool found = false;
  std::string names;
  for (const auto& [name, t] : nav::kSegmentTypeNames) {
    names += std::string(names.empty() ? "" : ", ") + name;
    if (type == name) {
      s.type = t;
      found = true;
    }
  }
  if (!found) map.failAtKey("type", "unknown segment type '" + type + "' (expected one of " + names + ")");
  const std::vector<std::string_view> allowed = allowedKeys(s.type);
  for (const auto& entry : node->entries()) {
    if (entry.key == "type" || entry.key == "duration" || entry.key == "ramp") continue;
    bool ok = false;
    for (const auto a : allowed) ok = ok || a == entry.key;
    if (!ok) throw ConfigError(entry.key_location, "parameter '" + entry.key + "' is not valid for a '" + type + "' segment");
  }
  s.duration = map.quantity("duration", "s");
  if (!(s.duration > 0.0)) map.failAtKey("duration", "duration must be positive");
  s.ramp = map.quantity("ramp", "s", 0.0);
  s.speed_change = map.quantity("speed_change", "m/s", 0.0);
  s.climb_rate = map.quantity("climb_rate", "m/s", 0.0);
  s.heading_change = map.quantity("heading_change", "rad", 0.0);
  s.pitch_change = map.quantity("pitch_change", "rad", 0.0);
  s.pitch_pulse = map.quantity("pitch_pulse", "rad", 0.0);
  s.roll_change = map.quantity("roll_change", "rad", 0.0);
  s.roll_pulse = map.quantity("roll_pulse", "rad", 0.0);
  auto requireSign = [&](const char* key, double v, int sign) {
    if (!(v * sign > 0.0)) map.failAtKey(key, "'" + type + "' needs " + key + (sign > 0 ? " > 0" : " < 0"));
  };
  switch (s.type) {
    case nav::SegmentType::kAccelerate: requireSign("speed_change", s.speed_change, +1); break;
    case nav::SegmentType::kDecelerate: requireSign("speed_change", s.speed_change, -1); break;
    case nav::SegmentType::kClimb: requireSign("climb_rate", s.climb_rate, +1); break;
    case nav::SegmentType::kDescend: requireSign("climb_rate", s.climb_rate, -1); break;
    case nav::SegmentType::kTurn:
      if (s.heading_change == 0.0) map.fail(nullptr, "'turn' needs a non-zero heading_change");
      break;
    case nav::SegmentType::kPitch:
      if (s.pitch_change == 0.0 && s.pitch_pulse == 0.0) map.fail(nullptr, "'pitch' needs pitch_change or pitch_pulse");
      break;
    case nav::SegmentType::kRoll:
      if (s.roll_change == 0.0 && s.roll_pulse == 0.0) map.fail(nullptr, "'roll' needs roll_change or roll_pulse");
      break;
    default: break;
  }
  return s;
}

}  // namespace

nav::ImuArrayCalibration loadImuArrayCalibration(const std::string& path) {
  const ConfigMap root(ConfigNode::loadFile(path), "IMU array calibration");
  // calibration_report: what `imanav calibrate` writes about its estimate (not read).
  root.rejectUnknownKeys({"reference_imu", "imus", "calibration_report"});
  nav::ImuArrayCalibration out;
  const auto& imus = root.sequence("imus");
  for (std::size_t j = 0; j < imus.size(); ++j) {
    const ConfigMap imu(imus[j], "IMU entry");
    imu.rejectUnknownKeys({"name", "accel", "gyro", "rotation_from_reference"});
    nav::ImuDeterministicErrors e;
    e.accel = readTriad(imu.map("accel"), "m/s^2");
    e.gyro = readTriad(imu.map("gyro"), "rad/s");
    if (imu.has("rotation_from_reference")) {
      // Euler angles (eq. 4 convention) of IMU j axes w.r.t. the reference
      // axes: C_j^ref = nav::dcmFromEuler(yaw, pitch, roll), R = (C_j^ref)^T.
      const Eigen::Vector3d ypr = imu.vector3("rotation_from_reference", "rad");
      e.rotation_from_reference = nav::dcmFromEuler({ypr.x(), ypr.y(), ypr.z()}).transpose();
    }
    const std::string name = imu.text("name", "IMU" + std::to_string(j));
    for (std::size_t k = 0; k < out.names.size(); ++k) {
      if (out.names[k] == name) imu.failAtKey("name", "IMU name '" + name + "' is used twice", "give every IMU its own name");
    }
    out.names.push_back(name);
    out.imus.push_back(e);
  }
  if (root.has("reference_imu")) {
    const std::int64_t reference = root.integer("reference_imu");
    if (reference < 0 || reference >= static_cast<std::int64_t>(out.imus.size())) {
      root.failAtKey("reference_imu", "reference_imu out of range",
                     "an index 0.." + std::to_string(out.imus.size() - 1) + " into imus");
    }
    out.reference_imu = static_cast<int>(reference);
  }
  return out;
}

nav::ImuNoiseModel loadImuNoiseModel(const std::string& path) {
  const ConfigMap root(ConfigNode::loadFile(path), "IMU noise model (a map with 'gyro' and 'accel')");
  root.rejectUnknownKeys({"gyro", "accel"});
  nav::ImuNoiseModel m;
  m.gyro = readNoise(root.optional("gyro"), "gyro noise", "angle_random_walk", "rad/sqrt(s)", "rad/s",
                     "rate_random_walk", "rad/s/sqrt(s)", "rad");
  m.accel = readNoise(root.optional("accel"), "accel noise", "velocity_random_walk", "m/s/sqrt(s)", "m/s^2",
                      "acceleration_random_walk", "m/s^2/sqrt(s)", "m/s");
  return m;
}

nav::MotionDefinition loadMotionDefinition(const std::string& path) {
  const ConfigMap root(ConfigNode::loadFile(path), "motion definition (a map with 'initial' and 'segments')");
  root.rejectUnknownKeys({"imu_rate", "initial", "segments"});
  nav::MotionDefinition d;
  d.imu_rate = root.quantity("imu_rate", "Hz", 100.0);
  if (!(d.imu_rate > 0.0)) root.failAtKey("imu_rate", "imu_rate must be positive");
  const ConfigMap init = root.map("initial");
  init.rejectUnknownKeys({"latitude", "longitude", "height", "speed", "yaw", "pitch", "roll"});
  d.initial_llh = Eigen::Vector3d(init.quantity("latitude", "rad"), init.quantity("longitude", "rad"),
                                  init.quantity("height", "m"));
  d.initial_speed = init.quantity("speed", "m/s", 0.0);
  if (d.initial_speed < 0.0) init.failAtKey("speed", "speed must be non-negative");
  d.initial_attitude.yaw = init.quantity("yaw", "rad", 0.0);
  d.initial_attitude.pitch = init.quantity("pitch", "rad", 0.0);
  d.initial_attitude.roll = init.quantity("roll", "rad", 0.0);
  const auto& segments = root.sequence("segments");
  for (const auto& n : segments) d.segments.push_back(readSegment(n));
  try {
    nav::TrajectoryGenerator check(d);  // feasibility and IMU-grid checks
  } catch (const nav::MotionError& e) {
    root.fail(e.segment() >= 0 ? segments[static_cast<std::size_t>(e.segment())] : nullptr, e.what());
  }
  return d;
}

nav::GnssSimConfig loadGnssSimConfig(const std::string& path) {
  const ConfigNodePtr node = ConfigNode::loadFile(path);
  nav::GnssSimConfig c;
  if (node->isNull()) return c;
  const ConfigMap root(node, "GNSS simulator settings");
  root.rejectUnknownKeys({"rate", "seed", "position_sigma", "velocity_sigma", "latency", "with_velocity", "outages", "jumps"});
  c.rate = root.quantity("rate", "Hz", c.rate);
  if (!(c.rate > 0.0)) root.failAtKey("rate", "rate must be positive");
  if (root.has("seed")) {
    const std::int64_t seed = root.integer("seed");
    if (seed < 0) root.failAtKey("seed", "seed must be a non-negative integer");
    c.seed = static_cast<std::uint64_t>(seed);
  }
  c.position_sigma_enu = root.vector3("position_sigma", "m", c.position_sigma_enu);
  c.velocity_sigma_enu = root.vector3("velocity_sigma", "m/s", c.velocity_sigma_enu);
  if ((c.position_sigma_enu.array() < 0.0).any()) root.failAtKey("position_sigma", "sigmas must be non-negative");
  if ((c.velocity_sigma_enu.array() < 0.0).any()) root.failAtKey("velocity_sigma", "sigmas must be non-negative");
  c.latency = fromSeconds(root.quantity("latency", "s", 0.0));
  if (c.latency < 0) root.failAtKey("latency", "latency must be non-negative");
  c.with_velocity = root.flag("with_velocity", c.with_velocity);
  if (root.has("outages")) {
    for (const auto& n : root.sequence("outages", true)) {
      const ConfigMap outage(n, "outage {start, end}");
      outage.rejectUnknownKeys({"start", "end"});
      nav::GnssOutage g{fromSeconds(outage.quantity("start", "s")), fromSeconds(outage.quantity("end", "s"))};
      if (g.end <= g.start) outage.fail(nullptr, "outage end must be after its start");
      c.outages.push_back(g);
    }
  }
  if (root.has("jumps")) {
    for (const auto& n : root.sequence("jumps", true)) {
      const ConfigMap jump(n, "jump {time, offset, duration}");
      jump.rejectUnknownKeys({"time", "offset", "duration"});
      nav::GnssJump g;
      g.time = fromSeconds(jump.quantity("time", "s"));
      g.offset_enu = jump.vector3("offset", "m");
      g.duration = fromSeconds(jump.quantity("duration", "s", 0.0));
      c.jumps.push_back(g);
    }
  }
  return c;
}

}  // namespace imanav::io

#include <array>
#include <utility>

#include "imanav/nav/motion.hpp"
#include "imanav/nav/trajectory.hpp"
#include "imanav/nav/yaml_quantity.hpp"

namespace imanav::nav {
namespace {

constexpr std::array<std::pair<const char*, SegmentType>, 10> kTypes{{
    {"static", SegmentType::kStatic},
    {"hold", SegmentType::kHold},
    {"cruise", SegmentType::kCruise},
    {"accelerate", SegmentType::kAccelerate},
    {"decelerate", SegmentType::kDecelerate},
    {"climb", SegmentType::kClimb},
    {"descend", SegmentType::kDescend},
    {"turn", SegmentType::kTurn},
    {"pitch", SegmentType::kPitch},
    {"roll", SegmentType::kRoll},
}};

// Keys each type accepts besides type/duration/ramp.
std::vector<std::string> allowedKeys(SegmentType t) {
  switch (t) {
    case SegmentType::kAccelerate:
    case SegmentType::kDecelerate:
      return {"speed_change"};
    case SegmentType::kClimb:
    case SegmentType::kDescend:
      return {"climb_rate"};
    case SegmentType::kTurn:
      return {"heading_change"};
    case SegmentType::kPitch:
      return {"pitch_change", "pitch_pulse"};
    case SegmentType::kRoll:
      return {"roll_change", "roll_pulse"};
    default:
      return {};
  }
}

MotionSegment readSegment(const YamlContext& ctx, const YAML::Node& n) {
  if (!n.IsMap()) ctx.fail(n, "expected a segment map {type: ..., duration: ...}");
  MotionSegment s;
  const YAML::Node type = ctx.require(n, "type");
  bool found = false;
  std::string names;
  for (const auto& [name, t] : kTypes) {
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
    case SegmentType::kAccelerate: requireSign("speed_change", s.speed_change, +1); break;
    case SegmentType::kDecelerate: requireSign("speed_change", s.speed_change, -1); break;
    case SegmentType::kClimb: requireSign("climb_rate", s.climb_rate, +1); break;
    case SegmentType::kDescend: requireSign("climb_rate", s.climb_rate, -1); break;
    case SegmentType::kTurn:
      if (s.heading_change == 0.0) ctx.fail(n, "'turn' needs a non-zero heading_change");
      break;
    case SegmentType::kPitch:
      if (s.pitch_change == 0.0 && s.pitch_pulse == 0.0) ctx.fail(n, "'pitch' needs pitch_change or pitch_pulse");
      break;
    case SegmentType::kRoll:
      if (s.roll_change == 0.0 && s.roll_pulse == 0.0) ctx.fail(n, "'roll' needs roll_change or roll_pulse");
      break;
    default: break;
  }
  return s;
}

}  // namespace

double MotionDefinition::duration() const {
  double t = 0.0;
  for (const auto& s : segments) t += s.duration;
  return t;
}

const char* segmentTypeName(SegmentType t) {
  for (const auto& [name, type] : kTypes) {
    if (type == t) return name;
  }
  return "?";
}

MotionDefinition loadMotionDefinition(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  if (!root.IsMap()) ctx.fail(root, "expected a map with 'initial' and 'segments'");
  MotionDefinition d;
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
    TrajectoryGenerator check(d);  // feasibility and IMU-grid checks
  } catch (const MotionError& e) {
    ctx.fail(e.segment() >= 0 ? segs[static_cast<std::size_t>(e.segment())] : root, e.what());
  }
  return d;
}

}  // namespace imanav::nav

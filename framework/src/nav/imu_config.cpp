#include "imanav/nav/imu_config.hpp"

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/yaml_quantity.hpp"

namespace imanav::nav {
namespace {

SensorTriadErrors readTriad(const YamlContext& ctx, const YAML::Node& n, const char* bias_unit) {
  SensorTriadErrors t;
  t.scale = ctx.vector3Or(n, "scale", "1", t.scale);
  t.nonorthogonality = ctx.vector3Or(n, "nonorthogonality", "rad", t.nonorthogonality);
  t.misalignment = ctx.vector3Or(n, "misalignment", "rad", t.misalignment);
  t.bias = ctx.vector3Or(n, "bias", bias_unit, t.bias);
  for (int i = 0; i < 3; ++i) {
    if (!(t.scale(i) > 0.0)) ctx.fail(n["scale"], "scale factors K = 1 + dK must be positive");
  }
  return t;
}

TriadNoise readNoise(const YamlContext& ctx, const YAML::Node& n, const char* white_key, const char* white_unit,
                     const char* rate_unit, const char* rw_key, const char* rw_unit, const char* quant_unit) {
  TriadNoise t;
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

}  // namespace

ImuArrayCalibration loadImuArrayCalibration(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  ImuArrayCalibration out;
  const YAML::Node imus = ctx.require(root, "imus");
  if (!imus.IsSequence() || imus.size() == 0) ctx.fail(imus, "expected a non-empty sequence of IMUs");
  for (std::size_t j = 0; j < imus.size(); ++j) {
    const YAML::Node n = imus[j];
    if (!n.IsMap()) ctx.fail(n, "expected a map describing one IMU");
    ImuDeterministicErrors e;
    e.accel = readTriad(ctx, ctx.require(n, "accel"), "m/s^2");
    e.gyro = readTriad(ctx, ctx.require(n, "gyro"), "rad/s");
    if (n["rotation_from_reference"]) {
      // Euler angles (eq. 4 convention) of IMU j axes w.r.t. the reference
      // axes: C_j^ref = dcmFromEuler(yaw, pitch, roll), R = (C_j^ref)^T.
      const Eigen::Vector3d ypr = ctx.vector3(n["rotation_from_reference"], "rad");
      e.rotation_from_reference = dcmFromEuler({ypr.x(), ypr.y(), ypr.z()}).transpose();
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

ImuNoiseModel loadImuNoiseModel(const std::string& path) {
  const YamlContext ctx(path);
  const YAML::Node root = YamlContext::loadFile(path);
  if (!root.IsMap()) ctx.fail(root, "expected a map with 'gyro' and 'accel'");
  ImuNoiseModel m;
  m.gyro = readNoise(ctx, root["gyro"], "angle_random_walk", "rad/sqrt(s)", "rad/s", "rate_random_walk",
                     "rad/s/sqrt(s)", "rad");
  m.accel = readNoise(ctx, root["accel"], "velocity_random_walk", "m/s/sqrt(s)", "m/s^2",
                      "acceleration_random_walk", "m/s^2/sqrt(s)", "m/s");
  return m;
}

}  // namespace imanav::nav

#include "imanav/io/kfgins_config.hpp"

#include <string>

#include "imanav/base/config_reader.hpp"
#include "imanav/base/units.hpp"

namespace imanav::io {
namespace {

// A KF-GINS vector: three plain numbers in the file's unit, converted to SI.
Eigen::Vector3d vectorIn(const ConfigMap& map, const std::string& key, const char* unit, std::string_view si,
                         const Eigen::Vector3d& fallback = Eigen::Vector3d::Zero()) {
  if (!map.has(key)) return fallback;
  const auto values = configNumberList(*map.required(key), 3);
  const double factor = units::convert(1.0, unit, si);
  return Eigen::Vector3d(values[0], values[1], values[2]) * factor;
}

Eigen::Vector3d requiredVector(const ConfigMap& map, const std::string& key, const char* unit, std::string_view si) {
  map.required(key);
  return vectorIn(map, key, unit, si);
}

}  // namespace

KfGinsConfig loadKfGinsConfig(const std::filesystem::path& file) {
  const ConfigMap root(ConfigNode::loadFile(file.string()), "KF-GINS configuration");
  root.rejectUnknownKeys({"imupath", "gnsspath", "outputpath", "imudatalen", "imudatarate", "starttime", "endtime",
                          "initpos", "initvel", "initatt", "initgyrbias", "initaccbias", "initgyrscale", "initaccscale",
                          "initposstd", "initvelstd", "initattstd", "initbgstd", "initbastd", "initsgstd", "initsastd",
                          "imunoise", "antlever"});
  KfGinsConfig c;
  c.imu_path = root.text("imupath");
  c.gnss_path = root.text("gnsspath");
  c.output_path = root.text("outputpath", "");
  c.imu_columns = static_cast<int>(root.integer("imudatalen", 7));
  if (c.imu_columns < 7) root.failAtKey("imudatalen", "imudatalen must be at least 7 (time, 3 angle and 3 velocity increments)");
  c.imu_rate_hz = root.number("imudatarate");
  if (!(c.imu_rate_hz >= 1.0 && c.imu_rate_hz <= 10000.0)) root.failAtKey("imudatarate", "imudatarate must be 1..10000 Hz");
  c.start_s = root.number("starttime", 0.0);
  const double end = root.number("endtime", -1.0);
  if (end != -1.0) {
    if (!(end > c.start_s)) root.failAtKey("endtime", "endtime must be after starttime (or -1: to the end of the file)");
    c.end_s = end;
  }
  const Eigen::Vector3d pos = requiredVector(root, "initpos", "1", "1");
  if (!(std::abs(pos.x()) <= 90.0)) root.failAtKey("initpos", "initpos latitude must be within +-90 deg");
  c.init_llh = Eigen::Vector3d(units::convert(pos.x(), "deg", "rad"), units::convert(pos.y(), "deg", "rad"), pos.z());
  c.init_vel_ned = vectorIn(root, "initvel", "m/s", "m/s");
  c.init_rpy = requiredVector(root, "initatt", "deg", "rad");
  c.gyro_bias_frd = vectorIn(root, "initgyrbias", "deg/h", "rad/s");
  c.accel_bias_frd = vectorIn(root, "initaccbias", "mGal", "m/s^2");
  c.gyro_scale_frd = vectorIn(root, "initgyrscale", "ppm", "1");
  c.accel_scale_frd = vectorIn(root, "initaccscale", "ppm", "1");
  c.pos_std_ned = vectorIn(root, "initposstd", "m", "m", Eigen::Vector3d::Constant(1.0));
  c.vel_std_ned = vectorIn(root, "initvelstd", "m/s", "m/s", Eigen::Vector3d::Constant(0.1));
  c.att_std_rpy = vectorIn(root, "initattstd", "deg", "rad", Eigen::Vector3d::Constant(units::convert(1.0, "deg", "rad")));
  const ConfigMap noise = root.map("imunoise");
  noise.rejectUnknownKeys({"arw", "vrw", "gbstd", "abstd", "gsstd", "asstd", "corrtime"});
  c.arw = requiredVector(noise, "arw", "deg/sqrt(h)", "rad/sqrt(s)");
  c.vrw = requiredVector(noise, "vrw", "m/s/sqrt(h)", "m/s/sqrt(s)");
  c.gbstd = vectorIn(noise, "gbstd", "deg/h", "rad/s");
  c.abstd = vectorIn(noise, "abstd", "mGal", "m/s^2");
  c.gsstd = vectorIn(noise, "gsstd", "ppm", "1");
  c.asstd = vectorIn(noise, "asstd", "ppm", "1");
  c.corrtime_s = units::convert(noise.number("corrtime", 1.0), "h", "s");
  if (!(c.corrtime_s > 0.0)) noise.failAtKey("corrtime", "corrtime must be positive (hours)");
  c.init_gyro_bias_std = vectorIn(root, "initbgstd", "deg/h", "rad/s", c.gbstd);
  c.init_accel_bias_std = vectorIn(root, "initbastd", "mGal", "m/s^2", c.abstd);
  c.init_gyro_scale_std = vectorIn(root, "initsgstd", "ppm", "1", c.gsstd);
  c.init_accel_scale_std = vectorIn(root, "initsastd", "ppm", "1", c.asstd);
  c.antenna_lever_frd = vectorIn(root, "antlever", "m", "m");
  for (const auto* v : {&c.pos_std_ned, &c.vel_std_ned, &c.att_std_rpy, &c.arw, &c.vrw, &c.gbstd, &c.abstd, &c.gsstd,
                        &c.asstd, &c.init_gyro_bias_std, &c.init_accel_bias_std, &c.init_gyro_scale_std,
                        &c.init_accel_scale_std}) {
    if ((v->array() < 0.0).any()) root.fail(nullptr, "standard deviations and noise densities must not be negative");
  }
  return c;
}

}  // namespace imanav::io

// `imanav import kfgins KFGINS.yaml --out PIPELINE.yaml`: a KF-GINS
// configuration turned into an imanav pipeline (docs/kfgins.md), with the
// noise model and, when KF-GINS gives initial biases or scale factors, a
// calibration file beside it. Units and frames are converted by the reader
// (io/kfgins_config.hpp); what imanav does not model yet is said in the
// pipeline's comments and on the console.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "imanav/base/config_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/kfgins_config.hpp"

namespace imanav::cli {
namespace {

namespace fs = std::filesystem;
using io::formatDouble;

std::string list(const Eigen::Vector3d& v, const char* unit = "") {
  std::string out = "[";
  for (int i = 0; i < 3; ++i) {
    out += (i ? ", " : "") + formatDouble(v(i)) + (*unit ? std::string(" ") + unit : std::string());
  }
  return out + "]";
}

// KF-GINS resolves data paths against its working directory; a path that
// exists there is taken, otherwise one next to the configuration file.
fs::path dataFile(const fs::path& written, const fs::path& config, const char* key) {
  if (written.empty()) throw ConfigError(SourceLocation::in(config.string()), std::string(key) + " is empty", "name the data file");
  std::vector<fs::path> tried{written, config.parent_path() / written};
  if (written.is_absolute()) tried.resize(1);
  for (const auto& candidate : tried) {
    if (fs::is_regular_file(candidate)) return fs::canonical(candidate);
  }
  throw ConfigError(SourceLocation::in(config.string()), std::string(key) + " '" + written.string() + "' not found",
                    "tried " + tried.front().string() + (tried.size() > 1 ? " and " + tried.back().string() : ""));
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

// The FRD vectors of KF-GINS in imanav's RFU body axes.
Eigen::Vector3d rfu(const Eigen::Vector3d& frd) { return io::kfginsFrdToRfu() * frd; }
// Per-axis values (scale factors, sigmas) of the FRD axes on the RFU axes:
// the same axes reordered, no sign (a scale factor is one of a diagonal matrix).
Eigen::Vector3d rfuAxes(const Eigen::Vector3d& frd) { return Eigen::Vector3d(frd.y(), frd.x(), frd.z()); }

int importKfgins(const fs::path& config_file, const fs::path& pipeline) {
  const io::KfGinsConfig c = io::loadKfGinsConfig(config_file);
  const fs::path imu = dataFile(c.imu_path, config_file, "imupath");
  const fs::path gnss = dataFile(c.gnss_path, config_file, "gnsspath");
  const fs::path stem = pipeline.parent_path() / pipeline.stem();
  const fs::path noise_file = stem.string() + "-noise.yaml";
  const fs::path calibration_file = stem.string() + "-calibration.yaml";
  std::vector<std::string> notes;

  // Stochastic model: KF-GINS gives one value per axis; imanav one per triad.
  auto largest = [&](const Eigen::Vector3d& v, const char* what) {
    if (v.maxCoeff() != v.minCoeff()) notes.push_back(std::string(what) + " differs between axes: the largest is used");
    return v.maxCoeff();
  };
  std::ostringstream noise;
  noise << "# IMU noise model imported from " << fs::absolute(config_file).string() << " (imunoise).\n"
        << "gyro:\n  angle_random_walk: " << formatDouble(largest(c.arw, "arw")) << " rad/sqrt(s)\n"
        << "  bias_instability: " << formatDouble(largest(c.gbstd, "gbstd")) << " rad/s\n"
        << "  bias_correlation_time: " << formatDouble(c.corrtime_s) << " s\n"
        << "accel:\n  velocity_random_walk: " << formatDouble(largest(c.vrw, "vrw")) << " m/s/sqrt(s)\n"
        << "  bias_instability: " << formatDouble(largest(c.abstd, "abstd")) << " m/s^2\n"
        << "  bias_correlation_time: " << formatDouble(c.corrtime_s) << " s\n";
  writeText(noise_file, noise.str());

  const bool has_calibration = !c.gyro_bias_frd.isZero() || !c.accel_bias_frd.isZero() ||
                               !c.gyro_scale_frd.isZero() || !c.accel_scale_frd.isZero();
  if (has_calibration) {
    const Eigen::Vector3d gyro_scale = rfuAxes(c.gyro_scale_frd) + Eigen::Vector3d::Ones();
    const Eigen::Vector3d accel_scale = rfuAxes(c.accel_scale_frd) + Eigen::Vector3d::Ones();
    std::ostringstream cal;
    cal << "# Initial IMU errors imported from " << fs::absolute(config_file).string()
        << " (initgyrbias, initaccbias, initgyrscale, initaccscale), in imanav's RFU body axes; removed from the\n"
        << "# samples before the filter (eq. 1 inverse).\nimus:\n  - name: kfgins\n"
        << "    accel: {scale: " << list(accel_scale) << ", bias: {value: " << list(rfu(c.accel_bias_frd)) << ", unit: m/s^2}}\n"
        << "    gyro: {scale: " << list(gyro_scale) << ", bias: {value: " << list(rfu(c.gyro_bias_frd)) << ", unit: rad/s}}\n";
    writeText(calibration_file, cal.str());
  }
  // The 21 states of KF-GINS when it estimates scale factors, else the 15.
  const bool scales = !c.gsstd.isZero() || !c.asstd.isZero() || !c.init_gyro_scale_std.isZero() ||
                      !c.init_accel_scale_std.isZero();
  if (c.imu_columns > 7) notes.push_back("imudatalen " + std::to_string(c.imu_columns) + ": only the first 7 columns are read");

  const double vel_sigma = c.vel_std_ned.maxCoeff();
  std::ostringstream y;
  y << "# Pipeline imported by `imanav import kfgins` from " << fs::absolute(config_file).string() << ".\n"
    << "# KF-GINS keys -> imanav parameters: docs/kfgins.md. Run: imanav run " << pipeline.filename().string()
    << " --out DIR (DIR/navresult.nav in KF-GINS's format, DIR/ins.csv imanav's).\n";
  for (const auto& n : notes) y << "# Not modelled: " << n << "\n";
  y << "graph: kfgins\n"
    << "vars: {starttime: " << formatDouble(c.start_s) << "}\n"
    << "nodes:\n"
    << "  replay:\n    plugin: csv_replay\n    params:\n"
    << "      format: kfgins\n      path: " << quoted(imu) << "\n      gnss_path: " << quoted(gnss) << "\n"
    << "      gnss_format: kfgins\n      kfgins_imu_rate_hz: " << formatDouble(c.imu_rate_hz) << "\n"
    << "      epoch_s: \"${starttime}\"        # KF-GINS starttime becomes t = 0\n"
    << "      start_s: 0\n";
  if (c.end_s) y << "      end_s: " << formatDouble(*c.end_s - c.start_s) << "            # endtime\n";
  y << "  ins:\n    plugin: single_imu_gps\n    params:\n"
    << "      calibration: " << (has_calibration ? quoted(fs::absolute(calibration_file)) : std::string("\"\"")) << "\n"
    << "      noise: " << quoted(fs::absolute(noise_file)) << "\n"
    << "      noise_scale: 1.0\n"
    << "      initialization: config\n      nav_frame: ned\n"
    << "      initial_latitude: " << formatDouble(c.init_llh.x()) << "   # rad (initpos)\n"
    << "      initial_longitude: " << formatDouble(c.init_llh.y()) << "\n"
    << "      initial_height: " << formatDouble(c.init_llh.z()) << "\n"
    << "      initial_velocity: " << list(c.init_vel_ned) << "   # N E D (initvel)\n"
    << "      initial_attitude: " << list(c.init_rpy) << "   # roll pitch yaw rad (initatt)\n"
    << "      initial_position_sigma: " << list(c.pos_std_ned) << "\n"
    << "      initial_velocity_sigma: " << formatDouble(vel_sigma) << "\n"
    << "      initial_attitude_sigma: " << list(c.att_std_rpy) << "\n"
    << "      error_states: " << (scales ? "biases_scales" : "biases") << "\n"
    << "      initial_gyro_bias_sigma: " << formatDouble(largest(c.init_gyro_bias_std, "initbgstd")) << "   # rad/s\n"
    << "      initial_accel_bias_sigma: " << formatDouble(largest(c.init_accel_bias_std, "initbastd")) << "   # m/s^2\n";
  if (scales) {
    y << "      initial_gyro_scale_sigma: " << formatDouble(largest(c.init_gyro_scale_std, "initsgstd")) << "\n"
      << "      initial_accel_scale_sigma: " << formatDouble(largest(c.init_accel_scale_std, "initsastd")) << "\n"
      << "      gyro_scale_sigma: " << formatDouble(largest(c.gsstd, "gsstd")) << "\n"
      << "      accel_scale_sigma: " << formatDouble(largest(c.asstd, "asstd")) << "\n";
  }
  if (!c.antenna_lever_frd.isZero()) {
    y << "      lever_arm: " << list(c.antenna_lever_frd) << "   # antlever, F R D\n      body_frame: frd\n";
  }
  y
    << "  navresult:\n    plugin: nav_writer\n"
    << "    params: {format: kfgins_nav, producer: ins, epoch_s: \"${starttime}\"}\n"
    << "  solution: {plugin: nav_writer}\n"
    << "connections:\n"
    << "  - replay.imu[0] -> ins.imu\n  - replay.gnss -> ins.gnss\n"
    << "  - ins.nav -> navresult.nav\n  - ins.nav -> solution.nav\n";
  writeText(pipeline, y.str());
  std::cout << pipeline.string() << ": pipeline written (noise model " << noise_file.filename().string()
            << (has_calibration ? ", calibration " + calibration_file.filename().string() : std::string()) << ")\n";
  for (const auto& n : notes) std::cout << "  not modelled: " << n << "\n";
  return kExitOk;
}

void addImportCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("import", "Turn another tool's configuration into an imanav pipeline");
  auto* kfgins = cmd->add_subcommand("kfgins", "A KF-GINS configuration (kf-gins.yaml) -> pipeline YAML");
  cmd->require_subcommand(1);
  auto config = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  kfgins->add_option("config", *config, "KF-GINS configuration YAML")->required();
  kfgins->add_option("--out", *out, "pipeline YAML to write")->required();
  kfgins->callback([&action, config, out] { action = [config, out] { return importKfgins(*config, *out); }; });
}

}  // namespace

const CommandRegistration kRegistration{"import", addImportCommand};

}  // namespace imanav::cli

// `imanav sim-drive`: a simulated car drive written as a recording in
// KF-GINS's files (docs/kfgins.md, "A simulated drive to try it on"): imu.txt
// (FRD increments), gnss.txt (fixes of the antenna, at the receiver's own
// times), truth.nav (the IMU's reference in KF-GINS's navresult layout) and
// kf-gins.yaml beside them. The library does the maths: the trajectory
// generator over a motion YAML (nav/trajectory.hpp), the IMU error and noise
// simulator over an errors and a noise YAML (nav/imu_noise.hpp), and the
// KF-GINS writers (io/kfgins.hpp); this file chooses the files and the
// receiver's times.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "imanav/base/config_error.hpp"
#include "imanav/base/gaussian.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/trajectory.hpp"
#include "imanav/runtime/data_files.hpp"

namespace imanav::cli {
namespace {

namespace fs = std::filesystem;
using io::describeDouble;
using io::formatDouble;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;
constexpr double kMGal = 1e-5;  // m/s^2

struct DriveArgs {
  std::string motion = "builtin:motion/car-drive.yaml";
  std::string errors = "builtin:calibration/car-mems.yaml";
  std::string noise = "builtin:calibration/car-mems-noise.yaml";
  std::string out;
  long long seed = 1;
  double duration = -1.0;      // < 0: the whole motion
  double gnss_rate = 4.0;      // Hz
  double gnss_offset = 0.0037;  // s after the IMU epoch
  double gnss_sigma_h = 0.02, gnss_sigma_v = 0.04;  // m
  std::vector<double> lever_arm{1.2, 0.3, -1.1};    // IMU to antenna, F R D [m]
  double sow = 456300.0;  // seconds of week of t = 0 (KF-GINS starttime)
};

// What a user's kf-gins.yaml states about the IMU besides its noise: the
// 1-sigma turn-on errors of its data sheet (P0 of the sensor states) and the
// Gauss-Markov sigma of the scale factors, in KF-GINS's units.
struct DataSheet {
  double gyro_bias_deg_h = 300.0;
  double accel_bias_mgal = 10.0 * 980.665;  // 10 mg
  double gyro_scale_ppm = 2000.0, accel_scale_ppm = 2000.0;
  double scale_drift_ppm = 1000.0;  // gsstd, asstd
};

ConfigError optionError(const char* option, const std::string& message, const std::string& hint) {
  SourceLocation where;
  where.file = std::make_shared<const std::string>(std::string("<command line ") + option + ">");
  return ConfigError(where, std::string(option) + ": " + message, hint);
}

// A file given on the command line (relative to the working directory) or
// "builtin:NAME", a file shipped in configs/.
std::string inputFile(const std::string& value, const char* option) {
  if (value.rfind("builtin:", 0) == 0) {
    const std::string found = findConfigFile(value.substr(8));
    if (found.empty()) {
      throw optionError(option, "shipped file " + value.substr(8) + " not found", "searched " + configSearchPathText());
    }
    return found;
  }
  std::error_code ec;
  if (!fs::is_regular_file(value, ec)) throw optionError(option, "file not found: " + value, "give an existing file or builtin:NAME");
  return fs::absolute(value).lexically_normal().string();
}

// A value of kf-gins.yaml: 12 significant digits (1e-10 deg of latitude is
// 1e-5 m), no "-0".
std::string number(double v) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, v + 0.0, std::chars_format::general, 12).ptr;
  return std::string(text, end);
}
std::string list(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}
std::string same3(double v) { return list(Eigen::Vector3d::Constant(v)); }

// The antenna's position at a truth sample (lever arm in RFU).
Eigen::Vector3d antenna(const nav::TruthSample& s, const Eigen::Vector3d& lever_rfu) {
  return s.nav.llh + nav::enuToLlhDelta(s.nav.llh, s.nav.q_nb.toRotationMatrix() * lever_rfu);
}

int simDrive(const DriveArgs& a) {
  const std::string motion_file = inputFile(a.motion, "MOTION");
  const std::string errors_file = inputFile(a.errors, "--errors");
  const std::string noise_file = inputFile(a.noise, "--noise");
  nav::MotionDefinition motion = io::loadMotionDefinition(motion_file);
  const nav::ImuArrayCalibration calibration = io::loadImuArrayCalibration(errors_file);
  if (calibration.imus.empty()) throw optionError("--errors", errors_file + " lists no IMU", "give one IMU's errors");
  const nav::ImuDeterministicErrors& errors = calibration.imus.front();
  const nav::ImuNoiseModel noise = io::loadImuNoiseModel(noise_file);

  std::vector<nav::TruthSample> truth = nav::generateTrajectory(motion);
  if (a.duration >= 0.0) {
    while (truth.size() > 2 && toSeconds(truth.back().nav.t) > a.duration + 1e-9) truth.pop_back();
  }
  if (truth.size() < 2) throw optionError("--duration", "less than one IMU interval", "give a longer duration");
  const Timestamp period = truth[1].nav.t - truth[0].nav.t;
  const double dt = toSeconds(period);
  const double per_fix = a.gnss_rate > 0.0 ? 1.0 / (a.gnss_rate * dt) : 0.0;
  const auto step = per_fix < 1e9 ? static_cast<std::size_t>(std::llround(per_fix)) : std::size_t{0};
  if (step == 0 || std::abs(per_fix - static_cast<double>(step)) > 1e-9) {
    throw optionError("--gnss-rate", "the GNSS period must be a whole number of IMU periods (" + describeDouble(dt) + " s)",
                      "e.g. 1, 2, 4, 5 or 10 Hz at 100 Hz");
  }
  if (a.gnss_offset < 0.0 || a.gnss_offset >= dt) {
    throw optionError("--gnss-offset", "must be in [0, " + describeDouble(dt) + ") s", "the receiver's time after the IMU epoch");
  }
  const double end_s = a.sow + toSeconds(truth.back().nav.t) + 1.0;
  if (a.sow < 0.0 || end_s >= 604800.0) {
    throw optionError("--sow", "the drive must lie in one GPS week [0, 604800) s", "give a smaller seconds of week");
  }
  if (a.lever_arm.size() != 3) throw optionError("--lever-arm", "needs 3 numbers F R D [m]", "e.g. --lever-arm 1.2 0.3 -1.1");
  const Eigen::Vector3d lever_frd(a.lever_arm[0], a.lever_arm[1], a.lever_arm[2]);
  const Eigen::Vector3d lever_rfu = io::kfginsFrdToRfu() * lever_frd;

  fs::create_directories(a.out);
  const fs::path out = fs::absolute(a.out).lexically_normal();
  const auto seed = static_cast<std::uint64_t>(a.seed);

  // IMU: the raw samples of epochs 1..N-1 (sample k is the interval (t_k-1, t_k]).
  nav::ImuSimulator imu(errors, noise, seed);
  io::KfGinsImuWriter imu_file(out / "imu.txt", io::KfGinsImuWriterOptions{a.sow});
  for (std::size_t k = 1; k < truth.size(); ++k) {
    nav::ImuMeasurement m;
    m.t = truth[k].nav.t;
    m.gyro = truth[k].w_ib_b;
    m.accel = truth[k].f_b;
    imu_file.write(imu.apply(m, dt), period);
  }
  imu_file.close();

  // GNSS: the antenna gnss_offset after every step-th epoch, its position
  // interpolated between the two epochs around the fix time, white noise.
  GaussianRng rng(seed * 0x9E3779B97F4A7C15ull + 0x6E55);
  const Eigen::Vector3d sigma_enu(a.gnss_sigma_h, a.gnss_sigma_h, a.gnss_sigma_v);
  const double w = a.gnss_offset / dt;
  io::KfGinsGnssWriter gnss_file(out / "gnss.txt", io::KfGinsGnssWriterOptions{a.sow, false});
  for (std::size_t k = 0; k + 1 < truth.size(); k += step) {
    const Eigen::Vector3d p0 = antenna(truth[k], lever_rfu), p1 = antenna(truth[k + 1], lever_rfu);
    const Eigen::Vector3d at = (1.0 - w) * p0 + w * p1;
    nav::GnssMeasurement fix;
    fix.t = truth[k].nav.t + fromSeconds(a.gnss_offset);
    fix.llh = at + nav::enuToLlhDelta(at, Eigen::Vector3d(rng() * sigma_enu.x(), rng() * sigma_enu.y(), rng() * sigma_enu.z()));
    fix.pos_std_enu = sigma_enu;
    fix.has_velocity = false;
    gnss_file.write(fix);
  }
  gnss_file.close();

  // The reference: the IMU's true state at every epoch.
  io::KfGinsNavWriter truth_file(out / "truth.nav", io::KfGinsNavWriterOptions{fromSeconds(a.sow)});
  for (const auto& s : truth) truth_file.write(s.nav);
  truth_file.close();

  // kf-gins.yaml: what a KF-GINS user writes for this drive.
  const nav::NavState& s0 = truth.front().nav;
  const io::KfGinsAttitude att = io::kfginsAttitude(s0.q_nb);
  const Eigen::Vector3d vel_ned = io::nedToEnu(s0.vel_enu);
  const DataSheet sheet;
  std::ostringstream y;
  y << "# KF-GINS configuration of a simulated car drive, written by `imanav sim-drive` (docs/kfgins.md).\n"
    << "# motion " << motion_file << ", true IMU errors " << errors_file << ", noise " << noise_file << ", seed "
    << a.seed << ";\n# GNSS " << number(a.gnss_rate) << " Hz, " << number(a.gnss_offset * 1e3)
    << " ms after the IMU epochs, of the antenna (antlever). truth.nav: the IMU's reference (navresult layout).\n"
    << "# The initial biases and scales are not given (an uncalibrated IMU): the filter estimates them.\n"
    << "imupath: \"imu.txt\"\ngnsspath: \"gnss.txt\"\noutputpath: \"./results\"\n"
    << "imudatalen: 7\nimudatarate: " << number(1.0 / dt) << "\n"
    << "starttime: " << formatDouble(a.sow) << "\nendtime: -1\n"
    << "initpos: " << list(Eigen::Vector3d(s0.llh.x() / kDeg, s0.llh.y() / kDeg, s0.llh.z())) << "   # deg, deg, m\n"
    << "initvel: " << list(vel_ned) << "   # m/s, N E D\n"
    << "initatt: " << list(Eigen::Vector3d(att.roll, att.pitch, att.yaw) / kDeg) << "   # deg, roll pitch yaw\n"
    << "initgyrbias: [0, 0, 0]\ninitaccbias: [0, 0, 0]\ninitgyrscale: [0, 0, 0]\ninitaccscale: [0, 0, 0]\n"
    << "initposstd: [0.1, 0.1, 0.2]\ninitvelstd: [0.05, 0.05, 0.05]\ninitattstd: [0.5, 0.5, 1.0]\n"
    << "imunoise:\n"
    << "  arw: " << same3(noise.gyro.white / kDeg * 60.0) << "   # deg/sqrt(h)\n"
    << "  vrw: " << same3(noise.accel.white * 60.0) << "   # m/s/sqrt(h)\n"
    << "  gbstd: " << same3(noise.gyro.bias_instability / kDegPerHour) << "   # deg/h\n"
    << "  abstd: " << same3(noise.accel.bias_instability / kMGal) << "   # mGal\n"
    << "  gsstd: " << same3(sheet.scale_drift_ppm) << "   # ppm\n"
    << "  asstd: " << same3(sheet.scale_drift_ppm) << "   # ppm\n"
    << "  corrtime: " << number(noise.gyro.bias_correlation_time / 3600.0) << "   # h\n"
    << "initbgstd: " << same3(sheet.gyro_bias_deg_h) << "   # deg/h (turn-on, data sheet)\n"
    << "initbastd: " << same3(sheet.accel_bias_mgal) << "   # mGal\n"
    << "initsgstd: " << same3(sheet.gyro_scale_ppm) << "   # ppm\n"
    << "initsastd: " << same3(sheet.accel_scale_ppm) << "   # ppm\n"
    << "antlever: " << list(lever_frd) << "   # m, F R D\n";
  {
    std::ofstream config(out / "kf-gins.yaml");
    config << y.str();
    if (!config) throw std::runtime_error("cannot write " + (out / "kf-gins.yaml").string());
  }
  std::printf("imanav sim-drive: %zu IMU samples, %zu GNSS fixes, %zu reference states, %.2f s (seed %lld) -> %s\n",
              imu_file.recordsWritten(), gnss_file.recordsWritten(), truth_file.recordsWritten(),
              toSeconds(truth.back().nav.t), a.seed, out.c_str());
  return kExitOk;
}

void addSimDriveCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "sim-drive", "Simulate a car drive and write it as a recording in KF-GINS files (imu.txt, gnss.txt, truth.nav, kf-gins.yaml)");
  auto a = std::make_shared<DriveArgs>();
  cmd->add_option("motion", a->motion, "Motion definition YAML (default: builtin:motion/car-drive.yaml, 380 s)");
  cmd->add_option("--out", a->out, "Folder to write (created)")->required();
  cmd->add_option("--seed", a->seed, "Seed of the IMU and GNSS noise")->check(CLI::NonNegativeNumber);
  cmd->add_option("--errors", a->errors, "True IMU errors, calibration YAML, first IMU (default: builtin:calibration/car-mems.yaml)");
  cmd->add_option("--noise", a->noise, "IMU noise model YAML (default: builtin:calibration/car-mems-noise.yaml)");
  cmd->add_option("--duration", a->duration, "Stop after this many seconds")->check(CLI::NonNegativeNumber);
  cmd->add_option("--gnss-rate", a->gnss_rate, "GNSS fix rate [Hz] (default 4)");
  cmd->add_option("--gnss-offset", a->gnss_offset, "Receiver time after the IMU epoch [s] (default 0.0037)");
  cmd->add_option("--gnss-sigma", a->gnss_sigma_h, "Horizontal GNSS position noise, 1 sigma [m] (default 0.02)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gnss-sigma-up", a->gnss_sigma_v, "Vertical GNSS position noise, 1 sigma [m] (default 0.04)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--lever-arm", a->lever_arm, "IMU to GNSS antenna, F R D [m] (default 1.2 0.3 -1.1)")->expected(3);
  cmd->add_option("--sow", a->sow, "GPS seconds of week of the start (KF-GINS starttime; default 456300)");
  cmd->callback([&action, a] { action = [a] { return simDrive(*a); }; });
}

}  // namespace

const CommandRegistration kRegistration{"sim-drive", addSimDriveCommand};

}  // namespace imanav::cli

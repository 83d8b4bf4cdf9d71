// `imanav calibrate SESSION_DIR [--session FILE] --out CALIB.yaml [--truth TRUTH.yaml]`:
// off-line IMU-array calibration (docs/calibration.md).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "imanav/calibration/calibration_yaml.hpp"
#include "imanav/calibration/calibrator.hpp"
#include "imanav/calibration/truth_compare.hpp"
#include "imanav/io/nav_yaml.hpp"

namespace imanav::cli {
namespace {

struct CalibrateArgs {
  std::string session;
  std::string session_file;
  std::string out;
  std::string truth;
};

// The folder of --out, created before the computation; false (with a message) when that fails.
bool prepareOutput(const std::string& out) {
  const std::filesystem::path dir = std::filesystem::path(out).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec || (!dir.empty() && !std::filesystem::is_directory(dir))) {
    std::cerr << "imanav calibrate: error: --out " << out << ": cannot create the folder " << dir.string() << ": "
              << ec.message() << "\n";
    return false;
  }
  if (std::filesystem::is_directory(out)) {
    std::cerr << "imanav calibrate: error: --out " << out << " is a folder; give the calibration file to write\n";
    return false;
  }
  return true;
}

int runCalibrate(const CalibrateArgs& a) {
  if (!prepareOutput(a.out)) return kExitFailure;
  const calibration::CalibrationSession session = calibration::readSession(a.session, a.session_file);
  std::fprintf(stderr, "imanav calibrate: gravity %.6f m/s^2 (%s)\n", session.gravity, session.gravity_source.c_str());
  calibration::CalibrationResult r;
  try {
    r = calibration::calibrateArray(session);
  } catch (const calibration::CalibrationError& e) {
    std::cerr << "imanav calibrate: error: " << e.what() << "\n";
    return kExitFailure;
  }
  calibration::writeCalibrationYaml(a.out, r);
  if (r.segments_detected) std::fprintf(stderr, "imanav calibrate: no segments given: %s\n", r.detection.c_str());
  for (const auto& m : r.mountings) std::fprintf(stderr, "imanav calibrate: %s\n", m.c_str());
  std::fprintf(stderr, "imanav calibrate: %zu IMUs, %d of %zu positions and %d rotations used, array frame from %s -> %s\n",
               r.estimate.imus.size(), r.used_positions, r.positions.size(), r.used_rotations,
               r.frame_from_normals ? "face normals" : "reference accelerometer", a.out.c_str());
  for (const auto& p : r.positions) {
    if (!p.flag.empty()) std::fprintf(stderr, "  flagged position %.3f .. %.3f s: %s\n", p.start, p.end, p.flag.c_str());
  }
  for (const auto& w : r.warnings) std::fprintf(stderr, "  warning: %s\n", w.c_str());
  if (!a.truth.empty()) {
    const nav::ImuArrayCalibration truth = io::loadImuArrayCalibration(a.truth);
    std::cout << calibration::groupErrorsJson(calibration::compareCalibrations(r.estimate, truth)) << "\n";
  }
  return kExitOk;
}

void addCalibrateCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("calibrate", "Estimate the eq. (1) calibration of an IMU array from a session folder");
  auto a = std::make_shared<CalibrateArgs>();
  cmd->add_option("session", a->session,
                  "Session folder: imu_k.csv (imanav dataset, e.g. from imanav sim) + session.yaml, or session.yaml "
                  "with imu_csv: naming user CSV options")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--session", a->session_file, "Session file to use instead of SESSION/session.yaml")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Calibration YAML to write (pipeline schema + std + report)")->required();
  cmd->add_option("--truth", a->truth, "Known calibration: print the largest error per parameter group as JSON")
      ->check(CLI::ExistingFile);
  cmd->callback([&action, a] { action = [a] { return runCalibrate(*a); }; });
}

}  // namespace

const CommandRegistration kCalibrateRegistration{"calibrate", addCalibrateCommand};

}  // namespace imanav::cli

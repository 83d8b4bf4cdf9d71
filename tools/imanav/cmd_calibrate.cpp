// `imanav calibrate SESSION_DIR --out CALIB.yaml [--truth TRUTH.yaml]`:
// off-line IMU-array calibration (docs/calibration.md).
#include <cstdio>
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
  std::string out;
  std::string truth;
};

int runCalibrate(const CalibrateArgs& a) {
  const calibration::CalibrationSession session = calibration::readSession(a.session);
  calibration::CalibrationResult r;
  try {
    r = calibration::calibrateArray(session);
  } catch (const calibration::CalibrationError& e) {
    std::cerr << "imanav calibrate: error: " << e.what() << "\n";
    return kExitFailure;
  }
  calibration::writeCalibrationYaml(a.out, r);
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
  cmd->add_option("session", a->session, "Session folder (imu_k.csv + session.yaml)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "Calibration YAML to write (pipeline schema + std + report)")->required();
  cmd->add_option("--truth", a->truth, "Known calibration: print the largest error per parameter group as JSON")
      ->check(CLI::ExistingFile);
  cmd->callback([&action, a] { action = [a] { return runCalibrate(*a); }; });
}

}  // namespace

const CommandRegistration kCalibrateRegistration{"calibrate", addCalibrateCommand};

}  // namespace imanav::cli

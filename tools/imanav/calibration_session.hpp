#pragma once
// `imanav sim --calibration-session`: simulated multi-position calibration
// session (docs/calibration.md). The options shared with `imanav sim`
// (--out, --calibration, --noise, --seed, --imus, --no-errors, --no-noise)
// are copied in by cmd_sim.cpp; addCalibrationSessionOptions adds the others.
#include <CLI/CLI.hpp>
#include <string>

namespace imanav::cli {

struct CalibrationSessionArgs {
  bool enabled = false;  // --calibration-session given
  std::string solid = "icosahedron";
  double dwell = 10.0;
  double rotation_time = 1.0;
  // Shared with `imanav sim`:
  std::string out;
  std::string calibration;  // file, builtin:NAME or empty (Table 1)
  std::string noise;        // file, builtin:NAME or empty (mems-noise.yaml)
  long long seed = 1;
  int imus = 0;             // 0 = every IMU of the calibration file
  bool no_errors = false;
  bool no_noise = false;
};

// Adds --calibration-session, --solid, --dwell, --rotation-time to `sim`.
void addCalibrationSessionOptions(CLI::App* sim_cmd, CalibrationSessionArgs& args);

// Writes DIR/imu_k.csv, session.yaml, truth.yaml, truth-effective.yaml; returns the exit code.
int runCalibrationSession(const CalibrationSessionArgs& args);

}  // namespace imanav::cli

#include "calibration_session.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "commands.hpp"
#include "imanav/calibration/calibration_yaml.hpp"
#include "imanav/calibration/session_sim.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "imanav/runtime/data_files.hpp"

namespace imanav::cli {
namespace {

namespace fs = std::filesystem;

// A file on the command line, builtin:NAME (shipped config) or the default.
std::string configFile(const std::string& value, const char* fallback, const char* option) {
  const std::string v = value.empty() ? std::string("builtin:") + fallback : value;
  const std::string path = v.rfind("builtin:", 0) == 0 ? findConfigFile(v.substr(8)) : v;
  if (path.empty() || !fs::exists(path)) throw std::runtime_error(std::string(option) + ": file not found: " + v);
  return path;
}

}  // namespace

void addCalibrationSessionOptions(CLI::App* cmd, CalibrationSessionArgs& a) {
  cmd->add_flag("--calibration-session", a.enabled,
                "Simulate a multi-position calibration session on a Platonic solid instead of a flight");
  cmd->add_option("--solid", a.solid, "Calibration solid (with --calibration-session)")
      ->check(CLI::IsMember({"cube", "octahedron", "dodecahedron", "icosahedron"}));
  cmd->add_option("--dwell", a.dwell, "Static time per face in s (with --calibration-session)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rotation-time", a.rotation_time, "Time of each rotation in s (with --calibration-session)")
      ->check(CLI::PositiveNumber);
}

int runCalibrationSession(const CalibrationSessionArgs& a) {
  calibration::SessionSimConfig c;
  c.solid = calibration::parseSolid(a.solid);
  c.calibration = io::loadImuArrayCalibration(configFile(a.calibration, "calibration/paper-table1.yaml", "--calibration"));
  if (a.no_errors) {
    for (auto& e : c.calibration.imus) e = nav::ImuDeterministicErrors{};
  }
  if (!a.no_noise) c.noise = io::loadImuNoiseModel(configFile(a.noise, "calibration/mems-noise.yaml", "--noise"));
  c.seed = static_cast<std::uint64_t>(a.seed);
  c.imu_count = a.imus;
  c.dwell = a.dwell;
  c.rotation_time = a.rotation_time;
  const calibration::SimulatedSession sim = calibration::simulateSession(c);
  const fs::path out(a.out);
  fs::create_directories(out);
  calibration::writeSession(out, sim.session);
  calibration::writeArrayCalibrationYaml(out / "truth.yaml", sim.truth, "True eq. (1) errors of this session.");
  calibration::writeArrayCalibrationYaml(out / "truth-effective.yaml", sim.effective,
                                         "truth.yaml with the biases plus the mean stochastic bias over the static samples.");
  std::size_t statics = 0;
  for (const auto& s : sim.session.segments) statics += s.kind == calibration::SegmentKind::kStatic ? 1 : 0;
  std::printf("imanav sim: calibration session (%s, %zu positions, seed %lld): %zu IMUs x %zu samples -> %s\n",
              a.solid.c_str(), statics, a.seed, sim.session.imu.size(), sim.session.imu.front().size(),
              fs::absolute(out).lexically_normal().c_str());
  return kExitOk;
}

}  // namespace imanav::cli

// Session folder round trip and the output YAML read by the pipelines' loader.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <Eigen/Geometry>

#include "imanav/base/config_error.hpp"
#include "imanav/calibration/calibration_yaml.hpp"
#include "imanav/calibration/mounting.hpp"
#include "imanav/calibration/session.hpp"
#include "imanav/calibration/solids.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/earth.hpp"
#include "support.hpp"

using namespace imanav::calibration;

TEST_CASE("calibration: Platonic solids have unit normals summing to zero", "[solids]") {
  const std::pair<Solid, std::size_t> solids[] = {
      {Solid::kCube, 6}, {Solid::kOctahedron, 8}, {Solid::kDodecahedron, 12}, {Solid::kIcosahedron, 20}};
  for (const auto& [s, n] : solids) {
    const auto normals = faceNormals(s);
    REQUIRE(normals.size() == n);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& v : normals) {
      CHECK(std::abs(v.norm() - 1.0) < 1e-12);
      sum += v;
    }
    CHECK(sum.norm() < 1e-12);
    CHECK(parseSolid(solidName(s)) == s);
  }
}

TEST_CASE("calibration: session folder round trip and loadable output YAML", "[files]") {
  SessionSimConfig c = calib_test::table1Config(21);
  c.solid = Solid::kDodecahedron;
  const SimulatedSession sim = simulateSession(c);
  const std::filesystem::path dir = std::filesystem::path(IMANAV_BINARY_DIR) / "test-calibration-session";
  std::filesystem::remove_all(dir);
  writeSession(dir, sim.session);
  const CalibrationSession back = readSession(dir);
  REQUIRE(back.imu.size() == sim.session.imu.size());
  REQUIRE(back.segments.size() == sim.session.segments.size());
  CHECK(back.segments[4].up_normal.isApprox(sim.session.segments[4].up_normal, 1e-12));
  CHECK(std::abs(back.latitude - sim.session.latitude) < 1e-12);
  const CalibrationResult a = calibrateArray(sim.session), b = calibrateArray(back);
  CHECK(compareCalibrations(a.estimate, b.estimate).at("accel_scale") < 1e-9);

  writeCalibrationYaml(dir / "calib.yaml", b);
  const imanav::nav::ImuArrayCalibration loaded = imanav::io::loadImuArrayCalibration((dir / "calib.yaml").string());
  REQUIRE(loaded.imus.size() == 5);
  for (const auto& [group, err] : compareCalibrations(loaded, b.estimate)) {
    INFO(group);
    CHECK(err < 1e-8);
  }
  CHECK(b.accel_std[0].scale.maxCoeff() > 0.0);
  CHECK(b.accel_std[0].scale.maxCoeff() < 1e-4);
}

namespace {

std::string readText(const std::filesystem::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const std::filesystem::path& f, const std::string& text) { std::ofstream(f) << text; }

// The session.yaml text with every line starting with `key:` replaced (removed when empty).
std::string replaceLine(const std::string& text, const std::string& key, const std::string& line) {
  std::istringstream in(text);
  std::string out, l;
  while (std::getline(in, l)) {
    if (l.rfind(key + ":", 0) == 0) {
      if (!line.empty()) out += line + "\n";
    } else {
      out += l + "\n";
    }
  }
  return out;
}

// A simulated 3-IMU session (the Table 1 errors, `seed`) and an emptied
// folder for it under the build tree, written there as session files.
struct SessionFolder {
  SimulatedSession sim;
  std::filesystem::path dir;
};
SessionFolder threeImuSession(int seed, const char* folder, bool write) {
  SessionSimConfig c = calib_test::table1Config(seed);
  c.imu_count = 3;
  SessionFolder f{simulateSession(c), std::filesystem::path(IMANAV_BINARY_DIR) / folder};
  std::filesystem::remove_all(f.dir);
  if (write) writeSession(f.dir, f.sim.session);
  return f;
}

}  // namespace

TEST_CASE("calibration: session.yaml without segments and gravity, rate checked", "[files]") {
  const auto [sim, dir] = threeImuSession(22, "test-calibration-bare-session", true);
  const std::filesystem::path yaml = sessionFile(dir);
  std::string text = readText(yaml);
  text = replaceLine(text, "gravity", "");
  text = text.substr(0, text.find("segments:"));
  writeText(yaml, text + "detection: {window: 0.8 s, gyro_ratio: 3.5, min_static: 4 s}\n");

  const CalibrationSession s = readSession(dir);
  CHECK(s.segments.empty());
  CHECK(s.detection.window == Approx(0.8));
  CHECK(s.detection.gyro_ratio == Approx(3.5));
  CHECK(s.gravity == Approx(imanav::nav::normalGravity(sim.session.latitude, 0.0)).epsilon(1e-12));
  CHECK(s.gravity_source.find("normal gravity") == 0);
  const CalibrationResult r = calibrateArray(s);
  CHECK(r.segments_detected);
  CHECK(r.used_positions == 20);
  CHECK(calibrationYaml(r).find("found 20 static positions") != std::string::npos);

  writeText(yaml, replaceLine(text, "imu_rate", "imu_rate: 62.5 Hz"));
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("session.yaml:") && Catch::Contains("imu_rate 62.5 Hz") &&
                                          Catch::Contains("gives 100 Hz"));
  writeText(yaml, replaceLine(text, "latitude", ""));
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("neither gravity nor latitude"));
  writeText(yaml, text + "detection: {margin: -1 s}\n");
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("session.yaml:") && Catch::Contains("margin must not be negative"));
  for (const char* tiny : {"1e-300 rad", "1e-30 rad", "0 rad"}) {
    writeText(yaml, replaceLine(text, "face_normal_std", std::string("face_normal_std: ") + tiny));
    CHECK_THROWS_WITH(readSession(dir), Catch::Contains("session.yaml:") &&
                                            Catch::Contains("face_normal_std must be between 1e-6 and 0.5 rad"));
  }
}

TEST_CASE("calibration: a plain imanav dataset folder with the session file elsewhere", "[files]") {
  const auto [sim, dir] = threeImuSession(23, "test-calibration-dataset-session", true);
  // The folder as `imanav sim` writes it (meta.yaml, imu_k.csv, gnss.csv,
  // truth.csv); the session file without imu_count, imu_rate and segments.
  const std::filesystem::path yaml = dir.parent_path() / "test-calibration-dataset-session.yaml";
  std::string text = readText(sessionFile(dir));
  std::filesystem::remove(sessionFile(dir));
  text = replaceLine(replaceLine(text, "imu_count", ""), "imu_rate", "");
  text = text.substr(0, text.find("segments:"));
  writeText(yaml, text);
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("no session file"));
  const CalibrationSession s = readSession(dir, yaml);
  REQUIRE(s.imu.size() == 3);
  CHECK(s.imu_rate_hz == Approx(100.0));
  CHECK(s.segments.empty());
  const CalibrationResult r = calibrateArray(s);
  CHECK(r.segments_detected);
  CHECK(r.used_positions == 20);
  const GroupErrors e = compareCalibrations(r.estimate, calib_test::inReferenceAccelFrame(sim.effective));
  CHECK(e.at("accel_scale") < 2e-4);
  CHECK(e.at("gyro_scale") < 2e-4);
  writeText(yaml, text + "imu_count: 4\n");
  CHECK_THROWS_WITH(readSession(dir, yaml), Catch::Contains("imu_count 4 but") && Catch::Contains("meta.yaml has 3"));
  std::filesystem::remove(imanav::io::datasetMetaFile(dir));
  writeText(yaml, text);
  CHECK_THROWS_WITH(readSession(dir, yaml), Catch::Contains("imu_count is missing"));
}

TEST_CASE("calibration: user CSV files in deg/s and g with an options file (imu_csv:)", "[files]") {
  const auto [sim, dir] = threeImuSession(24, "test-calibration-csv-session", false);
  std::filesystem::create_directories(dir);
  // One wide file, time in ms, gyro in deg/s, accel in g; IMU2 logged with
  // its y and z axes inverted (declared once in the options).
  const double g0 = 9.80665, deg = 180.0 / M_PI;
  {
    std::ofstream csv(dir / "array.csv");
    csv << std::setprecision(12) << "time_ms";
    for (int j = 0; j < 3; ++j) csv << ",gx" << j << ",gy" << j << ",gz" << j << ",ax" << j << ",ay" << j << ",az" << j;
    csv << "\n";
    for (std::size_t k = 0; k < sim.session.imu[0].size(); ++k) {
      csv << imanav::toSeconds(sim.session.imu[0][k].t) * 1e3;
      for (int j = 0; j < 3; ++j) {
        const auto& m = sim.session.imu[j][k];
        const Eigen::Vector3d flip = j == 2 ? Eigen::Vector3d(1, -1, -1) : Eigen::Vector3d(1, 1, 1);
        const Eigen::Vector3d w = flip.cwiseProduct(m.gyro) * deg, a = flip.cwiseProduct(m.accel) / g0;
        csv << "," << w.x() << "," << w.y() << "," << w.z() << "," << a.x() << "," << a.y() << "," << a.z();
      }
      csv << "\n";
    }
  }
  std::string imus;
  for (int j = 0; j < 3; ++j) {
    const std::string n = std::to_string(j);
    imus += "  - {index: " + n + ", gyro: [gx" + n + ", gy" + n + ", gz" + n + "], accel: [ax" + n + ", ay" + n +
            ", az" + n + "]" + (j == 2 ? ", axes: [x, -y, -z]" : "") + "}\n";
  }
  writeText(dir / "imu.yaml", "file: array.csv\ntime_column: time_ms\ntime_unit: ms\ngyro_unit: deg/s\naccel_unit: g\n"
                              "imus:\n" + imus);
  const std::string session = "imu_csv: imu.yaml\nimu_rate: 100 Hz\nlatitude: 0.5461 rad\nreference_imu: 0\n";
  writeText(sessionFile(dir), session);
  const CalibrationSession s = readSession(dir);
  REQUIRE(s.imu.size() == 3);
  REQUIRE(s.imu[2].size() == sim.session.imu[2].size());
  CHECK((s.imu[2][5].gyro - sim.session.imu[2][5].gyro).norm() < 1e-9);
  CHECK((s.imu[1][7].accel - sim.session.imu[1][7].accel).norm() < 1e-9);
  const CalibrationResult r = calibrateArray(s);
  CHECK(r.segments_detected);
  CHECK(r.used_positions == 20);
  const GroupErrors e = compareCalibrations(r.estimate, calib_test::inReferenceAccelFrame(sim.effective));
  CHECK(e.at("accel_scale") < 2e-4);
  CHECK(e.at("gyro_scale") < 2e-4);
  CHECK(e.at("misalignment") < 2e-4);

  writeText(sessionFile(dir), replaceLine(session, "imu_csv", "imu_csv: missing.yaml"));
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("session.yaml:") && Catch::Contains("imu_csv: no file"));
  writeText(sessionFile(dir), session + "imu_count: 2\n");
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("imu_count 2 but") && Catch::Contains("has 3 IMUs"));
  writeText(dir / "imu.yaml", "file: array.csv\ntime_column: time_ms\ngyro_unit: degrees\n");
  writeText(sessionFile(dir), session);
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("imu.yaml:") && Catch::Contains("gyro_unit"));
}

TEST_CASE("calibration: rotation_from_reference in session.yaml, as the calibration YAML writes it or as a matrix; "
          "malformed ones are located errors", "[files][mounting]") {
  SessionSimConfig c = calib_test::table1Config(24);
  c.imu_count = 3;
  const Eigen::Matrix3d upside_down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  c.calibration.imus[1].rotation_from_reference = upside_down;
  c.calibration.imus[2].rotation_from_reference = turned;
  SimulatedSession sim = simulateSession(c);
  const std::filesystem::path dir = std::filesystem::path(IMANAV_BINARY_DIR) / "test-calibration-given-rotation";
  std::filesystem::remove_all(dir);

  // writeSession keeps given rotations (as matrix rows).
  sim.session.rotation_from_reference = {std::nullopt, upside_down, std::nullopt};
  writeSession(dir, sim.session);
  const CalibrationSession round = readSession(dir);
  REQUIRE(round.rotation_from_reference.size() == 3);
  CHECK(!round.rotation_from_reference[0]);
  REQUIRE(round.rotation_from_reference[1]);
  CHECK((*round.rotation_from_reference[1] - upside_down).norm() < 1e-15);
  CHECK(!round.rotation_from_reference[2]);

  // The line the calibration YAML writes for IMU1, copied; IMU2 as a matrix (4 decimals, by index).
  sim.session.rotation_from_reference.clear();
  const std::string calib = calibrationYaml(calibrateArray(sim.session));
  const std::size_t imu1 = calib.find("name: IMU1");
  const std::size_t at = calib.find("rotation_from_reference: ", imu1) + std::string("rotation_from_reference: ").size();
  const std::string copied = calib.substr(at, calib.find('\n', at) - at);
  INFO(copied);
  writeSession(dir, sim.session);
  const std::filesystem::path yaml = sessionFile(dir);
  std::string text = readText(yaml);
  text = text.substr(0, text.find("segments:"));
  writeText(yaml, text + "rotation_from_reference:\n  IMU1: " + copied +
                      "\n  2: [[0.0001, -1, 0], [1, 0.0001, 0], [0, 0, 1]]\n");
  const CalibrationSession s = readSession(dir);
  REQUIRE(s.rotation_from_reference.size() == 3);
  CHECK(!s.rotation_from_reference[0]);
  REQUIRE(s.rotation_from_reference[1]);
  REQUIRE(s.rotation_from_reference[2]);
  CHECK((*s.rotation_from_reference[1] - upside_down).norm() < 1e-8);
  CHECK(rotationAngle(*s.rotation_from_reference[2], turned) < 2e-4);  // row i: IMU axis i in the reference axes
  CHECK((*s.rotation_from_reference[2] * s.rotation_from_reference[2]->transpose() - Eigen::Matrix3d::Identity()).norm() <
        1e-12);
  const CalibrationResult r = calibrateArray(s);
  REQUIRE(r.mountings.size() == 2);
  for (const std::string& m : r.mountings) CHECK(m.find("given in the session (the static data agree within") != std::string::npos);
  CHECK(r.estimate.imus[2].rotation_from_reference == *s.rotation_from_reference[2]);

  // Malformed: a ConfigError at the value (or key) of the entry, line after "rotation_from_reference:".
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
  const std::pair<const char*, const char*> bad[] = {
      {"IMU1: [[1, 0, 0], [0, 1, 0]]", "a matrix needs 3 rows, got 2"},
      {"IMU1: [[1, 0, 0], [0, 1, 0], [0, 0]]", "every row of the matrix needs 3 numbers"},
      {"IMU1: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]", "is a reflection (determinant -1), not a rotation"},
      {"IMU1: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]", "is not a rotation: R R^T differs from the identity by up to 0.1"},
      {"IMU1: [[0.7, 0.7, 0], [-0.7, 0.7, 0], [0, 0, 1]]", "is not a rotation"},
      {"IMU1: [90, 0]", "expected 3 Euler angles or a 3x3 matrix"},
      {"IMU1: 90 deg", "expected 3 Euler angles or a 3x3 matrix"},
      {"IMU1: [[1, 0, 0], [0, 1, 0], [0, 0, x]]", "x"},
      {"IMU9: [0, 0, 0]", "no IMU 'IMU9'"},
      {"IMU0: {value: [90, 0, 0], unit: deg}", "the reference IMU, must be the identity"},
  };
  for (const auto& [entry, message] : bad) {
    INFO(entry);
    writeText(yaml, text + "rotation_from_reference:\n  " + entry + "\n");
    try {
      readSession(dir);
      FAIL("no error");
    } catch (const imanav::ConfigError& e) {
      INFO(e.what());
      CHECK(e.file() == yaml.string());
      CHECK(e.line() == line);
      CHECK(e.column() > 2);
      CHECK(std::string(e.what()).find(message) != std::string::npos);
    }
  }
  writeText(yaml, text + "rotation_from_reference:\n  IMU1: [0, 0, 180 deg]\n  1: [0, 0, 180 deg]\n");
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("session.yaml:" + std::to_string(line + 1)) &&
                                          Catch::Contains("IMU '1' is given twice"));
}

TEST_CASE("calibration: an IMU file cut short is refused at its last line", "[files]") {
  // The mutation probe's unlocated case: imu_1.csv truncated at 45 s of a
  // 230 s session gave "static segment 38: IMU1 has only 0 samples".
  const auto [sim, dir] = threeImuSession(23, "test-calibration-cut-short", true);
  const std::filesystem::path imu1 = dir / "imu_1.csv";
  const std::string full = readText(imu1);
  std::size_t cut = 0;
  for (int line = 0; line < 4001; ++line) cut = full.find('\n', cut) + 1;  // the header and 4,000 samples
  writeText(imu1, full.substr(0, cut));
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("imu_1.csv:4001: error: IMU 1's samples end at 40 s, before the "
                                                      "end of the last segment of session.yaml") &&
                                          Catch::Contains("cut short"));
  // Without labelled segments: against the other IMUs.
  const std::filesystem::path yaml = sessionFile(dir);
  const std::string text = readText(yaml);
  writeText(yaml, text.substr(0, text.find("segments:")));
  CHECK_THROWS_WITH(readSession(dir), Catch::Contains("imu_1.csv:4001: error: IMU 1's samples end at 40 s, before the "
                                                      "other IMUs'"));
  writeText(imu1, full);
  CHECK_NOTHROW(readSession(dir));
}

// IMUs mounted in other orientations (raw axes, eq. 1 with R != I): the
// coarse rotation (signed axis permutation or general rotation) is found,
// reported as rotation_from_reference, and the fine parameters are as
// accurate as with aligned IMUs; implausible
// estimates and data in the wrong units are errors naming the IMU.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <filesystem>

#include "imanav/calibration/calibration_yaml.hpp"
#include "imanav/calibration/mounting.hpp"
#include "imanav/nav/attitude.hpp"
#include "support.hpp"

using namespace imanav::calibration;
using Eigen::Matrix3d;

namespace {

Matrix3d about(double angle_deg, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

// The 24 rotations that map axes onto signed axes.
std::vector<Matrix3d> allPermutations() {
  std::vector<Matrix3d> out;
  std::array<int, 3> p{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Matrix3d m = Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) m(i, p[i]) = (signs >> i) & 1 ? -1.0 : 1.0;
      if (m.determinant() > 0.0) out.push_back(m);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  return out;
}

// Upside down, 90 deg about z, both, and a cyclic axis permutation for IMU1..4.
SessionSimConfig mixedMountings(std::uint64_t seed) {
  SessionSimConfig c = calib_test::table1Config(seed);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  c.calibration.imus[1].rotation_from_reference = about(180, x);
  c.calibration.imus[2].rotation_from_reference = about(90, z);
  c.calibration.imus[3].rotation_from_reference = about(-90, z) * about(180, x);
  c.calibration.imus[4].rotation_from_reference = about(120, Eigen::Vector3d(1, 1, 1));
  return c;
}

}  // namespace

TEST_CASE("calibration: the 24 signed axis permutations snap to themselves and survive the YAML", "[mounting]") {
  const std::vector<Matrix3d> perms = allPermutations();
  REQUIRE(perms.size() == 24);
  imanav::nav::ImuArrayCalibration c;
  for (const Matrix3d& p : perms) {
    CHECK(nearestAxisPermutation(p * about(3.0, Eigen::Vector3d(0.3, -0.5, 1.0))) == p);
    c.imus.emplace_back().rotation_from_reference = p;
    c.names.push_back("imu" + std::to_string(c.names.size()));
  }
  const std::filesystem::path file = std::filesystem::path(IMANAV_BINARY_DIR) / "test-calibration-mountings.yaml";
  writeArrayCalibrationYaml(file, c, "24 mountings");
  const auto back = imanav::io::loadImuArrayCalibration(file.string());
  for (std::size_t j = 0; j < perms.size(); ++j) {
    INFO(j);
    CHECK(back.imus[j].rotation_from_reference.isApprox(perms[j], 1e-12));
  }
}

TEST_CASE("calibration: mixed mountings in raw axes calibrate as accurately as aligned IMUs, 3 seeds", "[mounting]") {
  GroupErrors worst_mixed, worst_aligned;
  for (std::uint64_t seed = 31; seed <= 33; ++seed) {
    const SessionSimConfig mixed = mixedMountings(seed);
    const SimulatedSession a = simulateSession(calib_test::table1Config(seed)), m = simulateSession(mixed);
    const CalibrationResult ra = calibrateArray(a.session), rm = calibrateArray(m.session);
    REQUIRE(rm.mountings.size() == 4);
    for (int j = 0; j < 5; ++j) {
      INFO("IMU" << j);
      CHECK((rm.estimate.imus[j].rotation_from_reference - mixed.calibration.imus[j].rotation_from_reference).norm() < 1e-12);
      CHECK(ra.estimate.imus[j].rotation_from_reference == Matrix3d::Identity());
    }
    CHECK(rm.used_positions == 20);
    CHECK(rm.used_rotations == 19);
    const GroupErrors ea = compareCalibrations(ra.estimate, a.effective), em = compareCalibrations(rm.estimate, m.effective);
    WARN("seed " << seed << " aligned " << groupErrorsJson(ea) << "\n        mixed   " << groupErrorsJson(em));
    for (const auto& [k, v] : ea) worst_aligned[k] = std::max(worst_aligned[k], v);
    for (const auto& [k, v] : em) worst_mixed[k] = std::max(worst_mixed[k], v);
  }
  for (const auto& [group, err] : worst_mixed) {
    INFO(group << " mixed " << err << " aligned " << worst_aligned[group]);
    CHECK(err < 1.5 * worst_aligned[group] + 2e-5);
  }
  CHECK(worst_mixed["accel_scale"] < 2e-4);
  CHECK(worst_mixed["gyro_scale"] < 2e-4);
  CHECK(worst_mixed["misalignment"] < 2e-4);
  CHECK(worst_mixed["accel_bias"] < 1e-3);
  CHECK(worst_mixed["gyro_bias"] < 1e-4);
}

TEST_CASE("calibration: mixed mountings without segments (raw axes, no labels) calibrate", "[mounting][detection]") {
  const SimulatedSession m = simulateSession(mixedMountings(34));
  CalibrationSession s = m.session;
  s.segments.clear();
  const CalibrationResult r = calibrateArray(s);
  CHECK(r.segments_detected);
  CHECK(r.used_rotations == 19);
  const GroupErrors e = compareCalibrations(r.estimate, calib_test::inReferenceAccelFrame(m.effective));
  WARN("mixed mountings, detected segments: " << groupErrorsJson(e));
  CHECK(e.at("accel_scale") < 2e-4);
  CHECK(e.at("gyro_scale") < 2e-4);
  CHECK(e.at("misalignment") < 2e-4);
  CHECK(e.at("gyro_nonorth") < 2e-4);
}

namespace {

// The truth re-expressed with the estimated rotation_from_reference of each
// IMU: for a general rotation the split between R and the fine misalignment
// is the Kabsch fit's; (I - [theta x]) R_true = (I - [(theta - phi) x]) R_est
// to first order, phi the rotation vector of R_true R_est^T.
imanav::nav::ImuArrayCalibration withMountings(imanav::nav::ImuArrayCalibration truth,
                                               const imanav::nav::ImuArrayCalibration& est) {
  for (std::size_t j = 0; j < truth.imus.size(); ++j) {
    const Eigen::AngleAxisd d(truth.imus[j].rotation_from_reference * est.imus[j].rotation_from_reference.transpose());
    for (auto* t : {&truth.imus[j].accel, &truth.imus[j].gyro}) t->misalignment -= d.angle() * d.axis();
    truth.imus[j].rotation_from_reference = est.imus[j].rotation_from_reference;
  }
  return truth;
}

}  // namespace

TEST_CASE("calibration: general mountings (30 deg about z, an oblique rotation) calibrate as accurately as aligned "
          "IMUs, 3 seeds", "[mounting]") {
  GroupErrors worst_general, worst_aligned;
  for (std::uint64_t seed = 41; seed <= 43; ++seed) {
    SessionSimConfig c = calib_test::table1Config(seed);
    c.calibration.names[3] = "bottom_left";
    c.calibration.imus[3].rotation_from_reference = about(30, Eigen::Vector3d::UnitZ());
    c.calibration.imus[4].rotation_from_reference = about(137, Eigen::Vector3d(0.3, -1.0, 0.6)) * about(180, Eigen::Vector3d::UnitX());
    c.calibration.imus[1].rotation_from_reference = about(180, Eigen::Vector3d::UnitX());
    const SimulatedSession a = simulateSession(calib_test::table1Config(seed)), g = simulateSession(c);
    const CalibrationResult ra = calibrateArray(a.session), rg = calibrateArray(g.session);
    REQUIRE(rg.mountings.size() == 4);
    CHECK(rg.mountings[2].find("bottom_left") == 0);
    CHECK(rg.mountings[2].find("a general rotation") != std::string::npos);
    CHECK(rg.mountings[0].find("a general rotation") == std::string::npos);
    CHECK((rg.estimate.imus[1].rotation_from_reference - c.calibration.imus[1].rotation_from_reference).norm() < 1e-12);
    for (int j : {3, 4}) {
      INFO("IMU" << j);
      // The coarse rotation within 1 deg of the true one: the Kabsch fit also
      // takes up the triads' small rotations (Table 1: up to 0.012 rad here);
      // R and theta together are checked below.
      CHECK(rotationAngle(rg.estimate.imus[j].rotation_from_reference, c.calibration.imus[j].rotation_from_reference) <
            M_PI / 180.0);
    }
    CHECK(rg.used_positions == 20);
    CHECK(rg.used_rotations == 19);
    const GroupErrors ea = compareCalibrations(ra.estimate, a.effective);
    const GroupErrors eg = compareCalibrations(rg.estimate, withMountings(g.effective, rg.estimate));
    WARN("seed " << seed << " aligned " << groupErrorsJson(ea) << "\n        general " << groupErrorsJson(eg));
    for (const auto& [k, v] : ea) worst_aligned[k] = std::max(worst_aligned[k], v);
    for (const auto& [k, v] : eg) worst_general[k] = std::max(worst_general[k], v);
  }
  for (const auto& [group, err] : worst_general) {
    INFO(group << " general " << err << " aligned " << worst_aligned[group]);
    CHECK(err < 1.5 * worst_aligned[group] + 2e-5);
  }
  CHECK(worst_general["accel_scale"] < 2e-4);
  CHECK(worst_general["gyro_scale"] < 2e-4);
  CHECK(worst_general["misalignment"] < 2e-4);
  CHECK(worst_general["accel_bias"] < 1e-3);
  CHECK(worst_general["gyro_bias"] < 1e-4);
}

TEST_CASE("calibration: a general mounting in raw axes without segments calibrates; the YAML keeps the rotation",
          "[mounting][detection]") {
  SessionSimConfig c = mixedMountings(44);
  c.calibration.imus[2].rotation_from_reference = about(-35, Eigen::Vector3d(1, 1, 0)) * about(90, Eigen::Vector3d::UnitZ());
  const SimulatedSession m = simulateSession(c);
  CalibrationSession s = m.session;
  s.segments.clear();
  const CalibrationResult r = calibrateArray(s);
  CHECK(r.segments_detected);
  CHECK(r.used_rotations == 19);
  const GroupErrors e = compareCalibrations(r.estimate, withMountings(calib_test::inReferenceAccelFrame(m.effective), r.estimate));
  WARN("mixed and general mountings, detected segments: " << groupErrorsJson(e));
  CHECK(e.at("accel_scale") < 2e-4);
  CHECK(e.at("gyro_scale") < 2e-4);
  CHECK(e.at("misalignment") < 2e-4);
  CHECK(e.at("gyro_nonorth") < 2e-4);
  const std::filesystem::path file = std::filesystem::path(IMANAV_BINARY_DIR) / "test-calibration-general-mounting.yaml";
  writeCalibrationYaml(file, r);
  const auto back = imanav::io::loadImuArrayCalibration(file.string());
  for (int j = 0; j < 5; ++j) {
    INFO("IMU" << j);
    CHECK((back.imus[j].rotation_from_reference - r.estimate.imus[j].rotation_from_reference).norm() < 1e-9);
  }
  for (const auto& [group, err] : compareCalibrations(back, r.estimate)) {
    INFO(group);
    CHECK(err < 1e-8);
  }
}

TEST_CASE("calibration: implausible estimates are an error naming the IMU and the reason", "[mounting][bad]") {
  SessionSimConfig c = calib_test::table1Config(36);
  c.calibration.names[2] = "top_right";
  c.calibration.imus[2].accel.scale = Eigen::Vector3d(1.0, 1.25, 1.0);
  CHECK_THROWS_WITH(calibrateArray(simulateSession(c).session),
                    Catch::Contains("top_right accelerometer") && Catch::Contains("not within 1 +- 0.1"));
  SessionSimConfig d = calib_test::table1Config(36);
  d.calibration.imus[4].gyro.misalignment = Eigen::Vector3d(0.0, 0.0, 0.15);
  CHECK_THROWS_WITH(calibrateArray(simulateSession(d).session),
                    Catch::Contains("IMU4 gyroscope") && Catch::Contains("misalignment"));
}

TEST_CASE("calibration: data in deg/s or g get a hint on units", "[units][bad]") {
  const SimulatedSession sim = simulateSession(calib_test::table1Config(37));
  CalibrationSession deg = sim.session;
  for (auto& m : deg.imu[1]) m.gyro *= 180.0 / M_PI;
  CHECK_THROWS_WITH(calibrateArray(deg), Catch::Contains("IMU1: the gyroscope") && Catch::Contains("deg/s"));
  CalibrationSession g = sim.session;
  for (auto& m : g.imu[0]) m.accel /= 9.81;
  CHECK_THROWS_WITH(calibrateArray(g), Catch::Contains("IMU0") && Catch::Contains("look like g"));
}

namespace {

// Mixed mountings with a general rotation of IMU4 (an oblique 25 deg after the cyclic permutation).
SessionSimConfig mixedAndGeneral(std::uint64_t seed) {
  SessionSimConfig c = mixedMountings(seed);
  c.calibration.names[2] = "bottom_right";
  c.calibration.imus[4].rotation_from_reference = about(25, Eigen::Vector3d(0.3, -1.0, 0.6)) * about(120, Eigen::Vector3d(1, 1, 1));
  return c;
}

// The angle [deg] the contradiction message gives: "... the measured rotation is X deg from the given one".
double contradictionAngle(const std::string& message) {
  const std::string key = "the measured rotation is ";
  const std::size_t at = message.find(key);
  return at == std::string::npos ? -1.0 : std::stod(message.substr(at + key.size()));
}

}  // namespace

TEST_CASE("calibration: rotations given in the session (mixed and general) calibrate as accurately as detected "
          "ones, 3 seeds", "[mounting]") {
  GroupErrors worst_given, worst_detected;
  for (std::uint64_t seed = 51; seed <= 53; ++seed) {
    const SessionSimConfig c = mixedAndGeneral(seed);
    const SimulatedSession m = simulateSession(c);
    CalibrationSession s = m.session;
    s.rotation_from_reference.resize(5);
    for (int j = 1; j < 5; ++j) s.rotation_from_reference[j] = c.calibration.imus[j].rotation_from_reference;
    const CalibrationResult rd = calibrateArray(m.session), rg = calibrateArray(s);
    REQUIRE(rg.mountings.size() == 4);
    for (int j = 1; j < 5; ++j) {
      INFO("IMU" << j << ": " << rg.mountings[j - 1]);
      CHECK(rg.mountings[j - 1].find("given in the session") != std::string::npos);
      CHECK(rd.mountings[j - 1].find("given in the session") == std::string::npos);
      CHECK(rg.estimate.imus[j].rotation_from_reference == c.calibration.imus[j].rotation_from_reference);
    }
    CHECK(rg.mountings[1].find("bottom_right") == 0);
    CHECK(rd.mountings[3].find("a general rotation") != std::string::npos);
    CHECK(rg.used_positions == 20);
    CHECK(rg.used_rotations == 19);
    // Given = the true R: compared with the truth as it is; the detected
    // general rotation splits R and theta its own way (withMountings).
    const GroupErrors eg = compareCalibrations(rg.estimate, m.effective);
    const GroupErrors ed = compareCalibrations(rd.estimate, withMountings(m.effective, rd.estimate));
    WARN("seed " << seed << " given    " << groupErrorsJson(eg) << "\n        detected " << groupErrorsJson(ed));
    for (const auto& [k, v] : eg) worst_given[k] = std::max(worst_given[k], v);
    for (const auto& [k, v] : ed) worst_detected[k] = std::max(worst_detected[k], v);
  }
  for (const auto& [group, err] : worst_given) {
    INFO(group << " given " << err << " detected " << worst_detected[group]);
    CHECK(err < 1.5 * worst_detected[group] + 2e-5);
  }
  CHECK(worst_given["accel_scale"] < 2e-4);
  CHECK(worst_given["gyro_scale"] < 2e-4);
  CHECK(worst_given["misalignment"] < 2e-4);
  CHECK(worst_given["accel_bias"] < 1e-3);
  CHECK(worst_given["gyro_bias"] < 1e-4);
}

TEST_CASE("calibration: a given rotation the static data contradict is an error naming the IMU and the angle",
          "[mounting][bad]") {
  const SessionSimConfig c = mixedAndGeneral(54);
  const SimulatedSession m = simulateSession(c);
  const Eigen::Vector3d axis(1.0, 2.0, -3.0);
  const auto calibrateWith = [&](int j, const Matrix3d& r) {
    CalibrationSession s = m.session;
    s.rotation_from_reference.resize(5);
    s.rotation_from_reference[j] = r;
    return calibrateArray(s);
  };
  const auto errorOf = [&](int j, const Matrix3d& r) -> std::string {
    try {
      calibrateWith(j, r);
    } catch (const CalibrationError& e) {
      return e.what();
    }
    return "";
  };
  // 10 deg off: measured within the triad's small rotation (< 1 deg, Table 1) of 10 deg.
  const std::string off10 = errorOf(2, about(10, axis) * c.calibration.imus[2].rotation_from_reference);
  INFO(off10);
  CHECK(off10.find("bottom_right: the static data contradict the rotation_from_reference given in the session") == 0);
  CHECK(off10.find("hint:") != std::string::npos);
  CHECK(std::abs(contradictionAngle(off10) - 10.0) < 1.0);
  // Upside down forgotten (identity given): 180 deg.
  const std::string flipped = errorOf(1, Matrix3d::Identity());
  INFO(flipped);
  CHECK(flipped.find("IMU1:") == 0);
  CHECK(std::abs(contradictionAngle(flipped) - 180.0) < 1.0);
  // A general rotation given as the nearest axis permutation (25 deg off).
  const std::string general = errorOf(4, about(120, Eigen::Vector3d(1, 1, 1)));
  INFO(general);
  CHECK(std::abs(contradictionAngle(general) - 25.0) < 1.0);
  // 2 deg off is within the 5 deg snapping threshold: used as given.
  const CalibrationResult near = calibrateWith(3, about(2, axis) * c.calibration.imus[3].rotation_from_reference);
  REQUIRE(near.mountings.size() == 4);
  CHECK(near.mountings[2].find("given in the session") != std::string::npos);
  CHECK(rotationAngle(near.estimate.imus[3].rotation_from_reference, c.calibration.imus[3].rotation_from_reference) ==
        Approx(2.0 * M_PI / 180.0).epsilon(1e-9));
}

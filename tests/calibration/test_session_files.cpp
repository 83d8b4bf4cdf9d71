// Session folder round trip and the output YAML read by the pipelines' loader.
#include <catch2/catch.hpp>
#include <filesystem>

#include "imanav/calibration/calibration_yaml.hpp"
#include "imanav/calibration/session.hpp"
#include "imanav/calibration/solids.hpp"
#include "imanav/io/nav_yaml.hpp"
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

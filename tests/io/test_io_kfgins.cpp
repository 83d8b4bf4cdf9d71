#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <Eigen/LU>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/text_table.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::nav;
using namespace imanav::io;
using Catch::Matchers::Contains;

namespace {

const std::filesystem::path kReplay = std::filesystem::path(IMANAV_SOURCE_DIR) / "tests/data/replay";

std::vector<double> firstLineNumbers(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string_view> fields;
  splitFields(line, Delimiter::Whitespace, fields);
  std::vector<double> values;
  for (const auto field : fields) values.push_back(*parseFiniteDouble(field).value);
  return values;
}

}  // namespace

TEST_CASE("KF-GINS FRD body axes map to imanav RFU body axes", "[io]") {
  const Eigen::Matrix3d m = kfginsFrdToRfu();
  const Eigen::Vector3d forward_frd(1, 0, 0), right_frd(0, 1, 0), down_frd(0, 0, 1);
  CHECK(m * forward_frd == Eigen::Vector3d(0, 1, 0));  // forward is imanav +y
  CHECK(m * right_frd == Eigen::Vector3d(1, 0, 0));    // right is imanav +x
  CHECK(m * down_frd == Eigen::Vector3d(0, 0, -1));    // down is imanav -z
  CHECK(m.determinant() == 1.0);
  CHECK((m.transpose() * m).isIdentity());
  CHECK(nedToEnu(Eigen::Vector3d(1, 2, 3)) == Eigen::Vector3d(2, 1, -3));
}

TEST_CASE("KF-GINS IMU increments become RFU rates", "[io]") {
  KfGinsImuOptions options;
  options.epoch_s = 456300.0;
  KfGinsImuReader reader(kReplay / "kfgins_imu.txt", options);
  const auto samples = readAll(reader);
  REQUIRE(samples.size() == 40);
  CHECK(samples[0].t == 0);
  CHECK(samples[1].t == 5'000'000);
  CHECK(samples.back().t == 39 * 5'000'000);

  const auto raw = firstLineNumbers(kReplay / "kfgins_imu.txt");
  const double dt = 0.005;  // first sample: 1 / rate_hz
  CHECK(samples[0].gyro.x() == Approx(raw[2] / dt));
  CHECK(samples[0].gyro.y() == Approx(raw[1] / dt));
  CHECK(samples[0].gyro.z() == Approx(-raw[3] / dt));
  CHECK(samples[0].accel.x() == Approx(raw[5] / dt));
  CHECK(samples[0].accel.y() == Approx(raw[4] / dt));
  CHECK(samples[0].accel.z() == Approx(-raw[6] / dt));

  Eigen::Vector3d mean_accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_gyro = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    mean_accel += s.accel / 40.0;
    mean_gyro += s.gyro / 40.0;
  }
  // Level and still, facing north at 30.44 deg N: specific force points up,
  // earth rate has a north (forward, +y) and an up (+z) component.
  CHECK(mean_accel.z() == Approx(9.7936).margin(0.01));
  CHECK(std::abs(mean_accel.x()) < 0.01);
  CHECK(mean_gyro.y() == Approx(7.292115e-5 * std::cos(30.4447858 * M_PI / 180)).margin(1e-5));
  CHECK(mean_gyro.z() == Approx(7.292115e-5 * std::sin(30.4447858 * M_PI / 180)).margin(1e-5));
}

TEST_CASE("KF-GINS IMU intervals: first sample from the rate, then measured", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu.txt",
                                 "100.00 0.01 0 0 0 0 -0.1\n"
                                 "100.01 0.01 0 0 0 0 -0.1\n"
                                 "100.03 0.01 0 0 0 0 -0.1\n");
  KfGinsImuOptions options;
  options.rate_hz = 100.0;
  options.validation.on_gap = Policy::Warn;
  options.validation.max_gap_factor = 1.5;
  KfGinsImuReader reader(file, options);
  const auto samples = readAll(reader);
  REQUIRE(samples.size() == 3);
  CHECK(samples[0].t == 100 * kNanosPerSecond);
  CHECK(samples[0].gyro.y() == Approx(1.0));
  CHECK(samples[1].gyro.y() == Approx(1.0));
  CHECK(samples[2].gyro.y() == Approx(1.0));  // 20 ms gap flagged: the nominal 10 ms is used
  CHECK(samples[2].accel.z() == Approx(10.0));
  CHECK(reader.report().gaps == 1);

  const auto eight = folder.write("imu8.txt", "100.00 0.01 0 0 0 0 -0.1 3.0\n");
  KfGinsImuReader odometer(eight);
  CHECK_THROWS_WITH(odometer.next(), Contains("imu8.txt:1: error: expected 7 fields, found 8"));
  CHECK_THROWS_WITH(KfGinsImuReader(file, KfGinsImuOptions{-1.0}), Contains("rate_hz must not be negative"));
}

TEST_CASE("KF-GINS GNSS 7-column file", "[io]") {
  KfGinsGnssOptions options;
  options.epoch_s = 456300.0;
  KfGinsGnssReader reader(kReplay / "kfgins_gnss.txt", options);
  const auto fixes = readAll(reader);
  REQUIRE(fixes.size() == 30);
  CHECK(fixes[0].t == 0);
  CHECK(fixes.back().t == 29 * kNanosPerSecond);
  CHECK(fixes[0].valid);
  CHECK_FALSE(fixes[0].has_velocity);
  CHECK(fixes[0].llh.x() == Approx(30.4447858 * M_PI / 180).epsilon(1e-9));
  CHECK(fixes[0].pos_std_enu == Eigen::Vector3d(0.009, 0.010, 0.019));
}

TEST_CASE("KF-GINS GNSS 13-column file carries NED velocity", "[io]") {
  KfGinsGnssReader reader(kReplay / "kfgins_gnss_vel.txt");
  const auto fixes = readAll(reader);
  REQUIRE(fixes.size() == 30);
  CHECK(fixes[0].t == 456300 * kNanosPerSecond);
  CHECK(fixes[0].has_velocity);
  CHECK(fixes[0].vel_enu == Eigen::Vector3d(1.0, 2.0, 0.1));
  CHECK(fixes[0].pos_std_enu == Eigen::Vector3d(0.009, 0.010, 0.019));
  CHECK(fixes[0].vel_std_enu == Eigen::Vector3d(0.02, 0.02, 0.04));
}

TEST_CASE("KF-GINS GNSS bad files", "[io]") {
  testing::TempFolder folder;
  auto error = [&](const std::string& text) -> std::string {
    try {
      KfGinsGnssReader reader(folder.write("gnss.txt", text));
      readAll(reader);
    } catch (const DataError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK_THAT(error("1.0 30 114 20 0.1 0.1 0.2 9\n"), Contains("gnss.txt:1: error: a KF-GINS GNSS file has 7 or 13 columns"));
  CHECK_THAT(error("1.0 30 114 20 0.1 0.1 0.2\n1.0 30 114 20 0.1 0.1 0.2\n"), Contains("gnss.txt:2:1: error: field 1: duplicate"));
  CHECK_THAT(error("1.0 30 114 20 0.1 -0.1 0.2\n"), Contains("field 6: standard deviation must not be negative"));
  CHECK_THAT(error("1.0 30 114 20 0.1 0.1\n"), Contains("a KF-GINS GNSS file has 7 or 13 columns, this one has 6"));
  CHECK_THAT(error("1.0 30 114 20 0.1 0.1 0.2\n2.0 30 114 20 0.1 0.1 0.2"), Contains("no error"));
  CHECK_THAT(error("1.0 30 114 20 0.1 0.1 0.2\n2.0 30 114 20 0.1 0.1"), Contains("truncated"));
  CHECK_THAT(error("\n\n"), Contains("gnss.txt: error: file is empty"));
}

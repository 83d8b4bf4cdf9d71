#include <catch2/catch.hpp>

#include <numbers>

#include "imanav/io/dataset.hpp"
#include "imanav/io/imu_csv.hpp"
#include "imanav/io/text_table.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::nav;
using namespace imanav::io;

namespace {

const std::filesystem::path kReplay = std::filesystem::path(IMANAV_SOURCE_DIR) / "tests/data/replay";

}  // namespace

TEST_CASE("replay sample dataset reads and rewrites to identical files", "[io]") {
  const Dataset sample = readDataset(kReplay / "dataset");
  CHECK(sample.meta.imu_count == 2);
  CHECK(sample.meta.imu_rate_hz == 100.0);
  REQUIRE(sample.meta.imu_mounts.size() == 2);
  CHECK(sample.meta.imu_mounts[1].position_b == Eigen::Vector3d(0.05, 0, 0));
  CHECK(sample.meta.imu_mounts[1].q_bs.x() == 1.0);
  REQUIRE(sample.imu.size() == 2);
  CHECK(sample.imu[0].size() == 40);
  CHECK(sample.imu[1].size() == 40);
  CHECK(sample.gnss.size() == 4);
  CHECK(sample.truth.size() == 40);
  CHECK(sample.imu[1][0].accel.z() == -9.7936);  // IMU 1 is mounted upside down
  CHECK(sample.truth[0].f_b.z() == 9.7936);

  testing::TempFolder folder;
  writeDataset(folder.path(), sample);
  for (const auto* name : {"meta.yaml", "imu_0.csv", "imu_1.csv", "gnss.csv", "truth.csv"}) {
    INFO(name);
    CHECK(testing::readText(folder.path() / name) == testing::readText(kReplay / "dataset" / name));
  }
}

TEST_CASE("replay sample wide IMU CSV with its YAML configuration", "[io]") {
  const auto all = loadImuCsvOptions(kReplay / "imu_wide.yaml");
  REQUIRE(all.size() == 1);
  ImuCsvReader reader(all.front());
  const auto samples = readAll(reader);
  REQUIRE(samples.size() == 60);
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (std::size_t i = 0; i < samples.size(); i += 2) {
    const ImuMeasurement& imu0 = samples[i];
    const ImuMeasurement& imu1 = samples[i + 1];
    REQUIRE(imu0.imu_index == 0);
    REQUIRE(imu1.imu_index == 1);
    REQUIRE(imu0.t == static_cast<Timestamp>(i / 2) * 10'000'000);
    REQUIRE(imu1.t == imu0.t);
    REQUIRE(imu1.gyro.isApprox(imu0.gyro, 1e-12));
    REQUIRE(imu1.accel.isApprox(imu0.accel, 1e-12));
  }
  CHECK(samples[0].gyro.x() == Approx(0.5 * kDeg));
  CHECK(samples[0].accel.z() == Approx(9.80665));
  CHECK(reader.report().records == 60);
  CHECK(reader.report().lines_read == 33);
}

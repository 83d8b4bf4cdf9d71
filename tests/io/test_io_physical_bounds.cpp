// Values beyond any physical one (physical_bounds.hpp) are corrupt records: a
// DataError at FILE:LINE:COLUMN naming the field, or a skipped record under
// Policy::Warn; never a sample handed to the mechanization.
#include <catch2/catch.hpp>

#include <string>

#include "imanav/io/data_error.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/imu_csv.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/rtklib.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::io;
using Catch::Matchers::Contains;

namespace {

template <class Reader>
std::string firstError(Reader& reader) {
  try {
    while (reader.next()) {
    }
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("physical bounds: a dataset IMU sample of 1e15 rad/s or 1e4 g is refused at its field", "[io][bounds]") {
  testing::TempFolder folder;
  const std::string header = std::string(kDatasetImuHeader) + "\n";
  const std::string good = "0.00,0.01,0.02,0.03,0.1,0.2,9.8\n";
  const auto rate = folder.write("imu_0.csv", header + good + "0.01,1e15,0.02,0.03,0.1,0.2,9.8\n");
  DatasetImuFileReader r1(rate, 0);
  const std::string e1 = firstError(r1);
  CHECK_THAT(e1, Contains("imu_0.csv:3:") && Contains("gyro_x_rad_s") && Contains("angular rate 1e+15 rad/s") &&
                     Contains("<= 100 rad/s"));
  const auto force = folder.write("imu_1.csv", header + good + "0.01,0.01,0.02,0.03,0.1,98066.5,9.8\n");
  DatasetImuFileReader r2(force, 0);
  CHECK_THAT(firstError(r2), Contains("imu_1.csv:3:") && Contains("specific force"));
  // Under Policy::Warn the record is skipped and counted, the rest read.
  ValidationOptions warn = ValidationOptions::forImu();
  warn.on_bad_record = Policy::Warn;
  DatasetImuFileReader r3(folder.write("imu_2.csv", header + good + "0.01,1e15,0,0,0,0,9.8\n0.02,0,0,0,0,0,9.8\n"), 0, warn);
  int records = 0;
  while (r3.next()) ++records;
  CHECK(records == 2);
  CHECK(r3.report().skipped == 1);
}

TEST_CASE("physical bounds: GNSS heights, velocities and sigmas beyond physics are refused", "[io][bounds]") {
  testing::TempFolder folder;
  const std::string header = std::string(kDatasetGnssHeader) + "\n";
  const auto height = folder.write("gnss.csv", header + "0,0.53,1.99,1e9,0,0,0,1,1,1,0.1,0.1,0.1,1,1\n");
  DatasetGnssFileReader g1(height);
  CHECK_THAT(firstError(g1), Contains("gnss.csv:2:") && Contains("height 1e+09 m"));
  const auto speed = folder.write("gnss2.csv", header + "0,0.53,1.99,20,-1e308,0,0,1,1,1,0.1,0.1,0.1,1,1\n");
  DatasetGnssFileReader g2(speed);
  CHECK_THAT(firstError(g2), Contains("gnss2.csv:2:") && Contains("velocity -1e+308 m/s"));
  // RTKLIB .pos with velocity columns: a velocity of 1e29 m/s.
  const std::string columns =
      "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  "
      "sdeu(m)  sdun(m) age(s)  ratio    vn(m/s)    ve(m/s)    vu(m/s)      sdvn     sdve     sdvu    sdvne    sdveu    sdvun\n";
  const auto pos = folder.write("sol.pos", columns +
                                    "2017/11/03 08:00:00.000   30.444785805  114.471866116    21.0950   1  18   0.0100   0.0090   "
                                    "0.0190  -0.0012   0.0020  -0.0030   1.00  999.9   1e29   0.1   0.0   0.01   0.01   0.01   0.0   0.0   0.0\n");
  RtklibPosReader rtk(pos);
  CHECK_THAT(firstError(rtk), Contains("sol.pos:2:") && Contains("velocity 1e+29 m/s"));
  // KF-GINS GNSS: a standard deviation of 1e300 m.
  const auto kf = folder.write("gnss.txt", "456300.0 30.44 114.47 20.9 1e300 0.02 0.02\n");
  KfGinsGnssReader kfg(kf);
  CHECK_THAT(firstError(kfg), Contains("gnss.txt:1:") && Contains("standard deviation 1e+300"));
}

TEST_CASE("physical bounds: a KF-GINS IMU increment of 1e13 rad per 10 ms is refused in SI", "[io][bounds]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu.txt", "456300.00 1e-5 2e-5 3e-5 1e-3 2e-3 9.8e-2\n"
                                            "456300.01 1e13 2e-5 3e-5 1e-3 2e-3 9.8e-2\n");
  KfGinsImuOptions o;
  o.rate_hz = 100.0;
  KfGinsImuReader r(file, o);
  CHECK_THAT(firstError(r), Contains("imu.txt:2:") && Contains("angular rate 1e+15 rad/s (in SI)") &&
                                Contains("gyro_unit"));
}

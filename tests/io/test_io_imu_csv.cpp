#include <catch2/catch.hpp>

#include <memory>
#include <numbers>

#include "imanav/base/config_node.hpp"
#include "imanav/io/data_error.hpp"
#include "imanav/io/imu_csv.hpp"
#include "imanav/io/imu_stream.hpp"
#include "imanav/io/text_table.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::nav;
using namespace imanav::io;
using Catch::Matchers::Contains;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ImuCsvOptions optionsFor(const std::filesystem::path& file) {
  ImuCsvOptions options;
  options.file = file;
  return options;
}

ImuCsvOptions parse(const std::string& yaml) { return ImuCsvOptions::fromConfig(ConfigNode::loadString(yaml, "imu.yaml")); }

ConfigError parseError(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("expected a ConfigError for:\n" << yaml);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("IMU CSV defaults read t,gx,gy,gz,ax,ay,az in SI units", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu.csv", "t,gx,gy,gz,ax,ay,az\n0.0,0.1,0.2,0.3,1,2,9.8\n0.01,0.1,0.2,0.3,1,2,9.8\n");
  ImuCsvReader reader(optionsFor(file));
  const auto records = readAll(reader);
  REQUIRE(records.size() == 2);
  CHECK(records[1].t == 10'000'000);
  CHECK(records[1].imu_index == 0);
  CHECK(records[0].gyro == Eigen::Vector3d(0.1, 0.2, 0.3));
  CHECK(records[0].accel == Eigen::Vector3d(1, 2, 9.8));
  CHECK(reader.report().records == 2);
}

TEST_CASE("IMU CSV converts deg/s, g, time unit, offset and axis mapping", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu.csv", "# logger v2\nms,wx,wy,wz,fx,fy,fz\n1000,10,20,30,0.5,0.25,-1\n1005,10,20,30,0.5,0.25,-1\n");
  ImuCsvOptions options = optionsFor(file);
  options.time_unit = TimeUnit::Milliseconds;
  options.time_offset_s = -1.0;
  options.gyro_unit = GyroUnit::DegPerSecond;
  options.accel_unit = AccelUnit::StandardGravity;
  options.imus.front().sensor_to_body = axisMappingFromNames({"x", "-y", "-z"});
  ImuCsvReader reader(options);
  const auto records = readAll(reader);
  REQUIRE(records.size() == 2);
  CHECK(records[0].t == 0);
  CHECK(records[1].t == 5'000'000);
  CHECK(records[0].gyro.x() == Approx(10 * kDeg));
  CHECK(records[0].gyro.y() == Approx(-20 * kDeg));
  CHECK(records[0].gyro.z() == Approx(-30 * kDeg));
  CHECK(records[0].accel.x() == Approx(0.5 * 9.80665));
  CHECK(records[0].accel.y() == Approx(-0.25 * 9.80665));
  CHECK(records[0].accel.z() == Approx(9.80665));
}

TEST_CASE("IMU CSV divides increments by the sample interval", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu.csv",
                                 "t,dax,day,daz,dvx,dvy,dvz\n"
                                 "0.00,0.001,0,0,0,0,0.098\n"
                                 "0.01,0.001,0,0,0,0,0.098\n"
                                 "0.02,0.002,0,0,0,0,0.196\n"
                                 "0.20,0.001,0,0,0,0,0.098\n");
  ImuCsvOptions options = optionsFor(file);
  options.gyro_unit = GyroUnit::RadIncrement;
  options.accel_unit = AccelUnit::MetersPerSecondIncrement;
  options.validation.on_gap = Policy::Warn;

  SECTION("the first sample is skipped when no nominal interval is configured") {
    ImuCsvReader reader(options);
    const auto records = readAll(reader);
    REQUIRE(records.size() == 3);
    CHECK(records[0].t == 10'000'000);
    CHECK(records[0].gyro.x() == Approx(0.1));
    CHECK(records[0].accel.z() == Approx(9.8));
    CHECK(records[1].gyro.x() == Approx(0.2));
    CHECK(records[2].gyro.x() == Approx(0.1));  // after the 180 ms gap: nominal 10 ms, not 80 ms
    CHECK(reader.report().skipped == 1);
    CHECK(reader.report().gaps == 1);
    CHECK_THAT(reader.report().warnings[0], Contains("first increment sample skipped"));
  }
  SECTION("a configured nominal interval keeps the first sample") {
    options.validation.nominal_interval_s = 0.01;
    ImuCsvReader reader(options);
    const auto records = readAll(reader);
    REQUIRE(records.size() == 4);
    CHECK(records[0].t == 0);
    CHECK(records[0].gyro.x() == Approx(0.1));
    CHECK(reader.report().skipped == 0);
  }
}

TEST_CASE("IMU CSV reads a wide whitespace file with several IMUs", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("wide.txt",
                                 "# two IMUs\n"
                                 "1.0  1 2 3 4 5 6   -1 -2 -3 -4 -5 -6\n"
                                 "# a comment in the middle\n"
                                 "\n"
                                 "1.1  1 2 3 4 5 6   -1 -2 -3 -4 -5 -6\n");
  ImuCsvOptions options = optionsFor(file);
  options.delimiter = Delimiter::Whitespace;
  options.has_header = false;
  ImuColumnSet second;
  second.imu_index = 5;
  second.gyro = {ColumnRef::byIndex(7), ColumnRef::byIndex(8), ColumnRef::byIndex(9)};
  second.accel = {ColumnRef::byIndex(10), ColumnRef::byIndex(11), ColumnRef::byIndex(12)};
  options.imus.push_back(second);
  ImuCsvReader reader(options);
  const auto records = readAll(reader);
  REQUIRE(records.size() == 4);
  CHECK(records[0].imu_index == 0);
  CHECK(records[1].imu_index == 5);
  CHECK(records[1].t == records[0].t);
  CHECK(records[1].gyro == Eigen::Vector3d(-1, -2, -3));
  CHECK(records[3].accel == Eigen::Vector3d(-4, -5, -6));
  CHECK(records[3].t == 1'100'000'000);
  CHECK(reader.report().records == 4);
  CHECK(reader.report().lines_read == 5);
}

TEST_CASE("IMU CSV column errors name the header line and the available columns", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu.csv", "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,0\n");
  ImuCsvOptions options = optionsFor(file);
  options.imus.front().gyro[1] = ColumnRef::byName("g_y");
  try {
    ImuCsvReader reader(options);
    FAIL("expected DataError");
  } catch (const DataError& e) {
    CHECK(e.line() == 1);
    CHECK_THAT(e.message(), Contains("no column named 'g_y'"));
    CHECK_THAT(e.hint(), Contains("t, gx, gy, gz, ax, ay, az"));
  }
  options.imus.front().gyro[1] = ColumnRef::byIndex(7);
  CHECK_THROWS_WITH(ImuCsvReader(options), Contains("column index 7 is beyond the header's 7 columns"));

  options = optionsFor(folder.write("raw.csv", "0,0,0,0,0,0\n"));
  options.has_header = false;
  ImuCsvReader narrow(options);
  CHECK_THROWS_WITH(narrow.next(), Contains("raw.csv:1: error: the configuration uses column index 6 but the rows have 6 fields"));
}

TEST_CASE("IMU CSV data errors follow the robustness policy", "[io]") {
  testing::TempFolder folder;
  const std::string header = "t,gx,gy,gz,ax,ay,az\n";
  auto firstError = [&](const std::string& body) -> std::string {
    ImuCsvReader reader(optionsFor(folder.write("imu.csv", header + body)));
    try {
      readAll(reader);
    } catch (const DataError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK_THAT(firstError("0,0,0,0,0,0,0\n0.01,0,0,0,0,-nan,0\n"), Contains("imu.csv:3:14: error: field 6 (ay): NaN"));
  CHECK_THAT(firstError("0,0,0,0,0,0,0\n0,0,0,0,0,0,0\n"), Contains("imu.csv:3:1: error: field 1 (t): duplicate timestamp"));
  CHECK_THAT(firstError("0,0,0,0,0,0,0\n-1,0,0,0,0,0,0\n"), Contains("time goes backwards"));
  CHECK_THAT(firstError("0,0,0,0,0,0,0\n0.01,0,0,0,0,0\n"), Contains("imu.csv:3: error: expected 7 fields, found 6"));
  CHECK_THAT(firstError("0,0,0,0,0,0,0\n0.01,0,0,0,0,0,1.2.3\n"), Contains("'1.2.3' is not a number"));
  CHECK_THAT(firstError(""), Contains("no data records"));
  CHECK_THROWS_WITH(ImuCsvReader(optionsFor(folder.write("empty.csv", ""))), Contains("empty.csv: error: file is empty"));
  CHECK_THROWS_WITH(ImuCsvReader(optionsFor(folder.path() / "nope.csv")), Contains("nope.csv: error: file not found"));
}

TEST_CASE("separate per-IMU CSV files merge into one time-ordered stream", "[io]") {
  testing::TempFolder folder;
  const std::string header = "t,gx,gy,gz,ax,ay,az\n";
  std::vector<std::unique_ptr<ImuSource>> sources;
  for (int k = 0; k < 2; ++k) {
    std::string body = header;
    for (int i = 0; i < 4; ++i) body += std::to_string(0.01 * i + 0.005 * k) + ",0,0,0,0,0," + std::to_string(k) + "\n";
    ImuCsvOptions options = optionsFor(folder.write("imu" + std::to_string(k) + ".csv", body));
    options.imus.front().imu_index = k;
    sources.push_back(std::make_unique<ImuCsvReader>(options));
  }
  ImuStreamMerger merger(std::move(sources));
  const auto merged = readAll(merger);
  REQUIRE(merged.size() == 8);
  for (std::size_t i = 0; i < merged.size(); ++i) {
    CHECK(merged[i].imu_index == static_cast<int>(i % 2));
    CHECK(merged[i].t == static_cast<Timestamp>(i) * 5'000'000);
  }
}

TEST_CASE("axis mappings accept rotations only", "[io]") {
  const Eigen::Matrix3d frd_to_rfu = axisMappingFromNames({"y", "x", "-z"});
  CHECK(frd_to_rfu * Eigen::Vector3d(1, 2, 3) == Eigen::Vector3d(2, 1, -3));
  CHECK_THROWS_WITH(axisMappingFromNames({"x", "y", "-z"}), Contains("mirrors"));
  CHECK_THROWS_WITH(axisMappingFromNames({"x", "x", "z"}), Contains("used twice"));
  CHECK_THROWS_WITH(axisMappingFromNames({"x", "y", "w"}), Contains("'w' is not an axis name"));
  CHECK(rotationMatrixProblem(Eigen::Matrix3d::Identity()).empty());
  CHECK_THAT(rotationMatrixProblem(Eigen::Matrix3d::Identity() * 2.0), Contains("not orthonormal"));
}

TEST_CASE("ImuCsvOptions::fromConfig reads every documented key", "[io]") {
  const ImuCsvOptions options = parse(R"(
file: wide.csv
delimiter: whitespace
header: false
time_column: 0
time_unit: us
time_offset_s: 2.5
gyro_unit: deg
accel_unit: m/s
standard_gravity: 9.81
axes: [y, x, -z]
imus:
  - {index: 0, gyro: [1, 2, 3], accel: [4, 5, 6]}
  - {index: 1, gyro: [7, 8, 9], accel: [10, 11, 12], axes: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]}
validation: {max_gap_factor: 3, nominal_interval_s: 0.005, on_bad_record: warn, on_gap: warn}
)");
  CHECK(options.file == "wide.csv");
  CHECK(options.delimiter == Delimiter::Whitespace);
  CHECK_FALSE(options.has_header);
  CHECK(options.time_column.index == 0);
  CHECK(options.time_unit == TimeUnit::Microseconds);
  CHECK(options.time_offset_s == 2.5);
  CHECK(options.gyro_unit == GyroUnit::DegIncrement);
  CHECK(options.accel_unit == AccelUnit::MetersPerSecondIncrement);
  CHECK(options.standard_gravity == 9.81);
  REQUIRE(options.imus.size() == 2);
  CHECK(options.imus[0].sensor_to_body == axisMappingFromNames({"y", "x", "-z"}));
  CHECK(options.imus[1].sensor_to_body == axisMappingFromNames({"x", "-y", "-z"}));
  CHECK(options.imus[1].accel[2].index == 12);
  CHECK(options.validation.max_gap_factor == 3);
  CHECK(options.validation.nominal_interval_s == 0.005);
  CHECK(options.validation.on_bad_record == Policy::Warn);
  CHECK(options.validation.on_gap == Policy::Warn);

  const ImuCsvOptions by_name = parse("file: a.csv\ntime_column: time\ngyro: [wx, wy, '3']\naccel: [fx, fy, fz]\nimu_index: 4\n");
  CHECK(by_name.time_column.name == "time");
  CHECK(by_name.imus.front().gyro[0].name == "wx");
  CHECK(by_name.imus.front().gyro[2].name == "3");
  CHECK(by_name.imus.front().imu_index == 4);
}

TEST_CASE("ImuCsvOptions: a data file that is a device or a folder is refused at its key", "[io]") {
  CHECK_THROWS_WITH(parse("delimiter: comma\nfile: /dev/zero\n"),
                    Contains("imu.yaml:2:7: error: file: /dev/zero is not a regular file (a directory, device or socket)"));
  CHECK_THROWS_WITH(parse("file: /tmp\n"), Contains("imu.yaml:1:7: error: file: /tmp is not a regular file"));
  CHECK_NOTHROW(parse("file: absent-until-the-reader-opens-it.csv\n"));
}

TEST_CASE("ImuCsvOptions::fromConfig errors name the YAML file, line and column", "[io]") {
  ConfigError e = parseError("file: a.csv\ngyro_units: deg/s\n");
  CHECK(e.file() == "imu.yaml");
  CHECK(e.line() == 2);
  CHECK(e.column() == 1);
  CHECK_THAT(e.what(), Contains("imu.yaml:2:1: error: IMU CSV options: unknown key 'gyro_units'"));
  CHECK_THAT(e.hint(), Contains("gyro_unit"));

  CHECK_THAT(parseError("file: a.csv\ngyro_unit: degree/s\n").what(), Contains("imu.yaml:2:12: error: gyro_unit: unknown unit 'degree/s'"));
  CHECK_THAT(parseError("file: a.csv\naxes: [x, y, -z]\n").what(), Contains("imu.yaml:2:7: error: axes: the mapping mirrors"));
  CHECK_THAT(parseError("file: a.csv\naxes: [[1, 0, 0], [0, 1, 0], [0, 0, 2]]\n").what(), Contains("not orthonormal"));
  CHECK_THAT(parseError("file: a.csv\ntime_offset_s: soon\n").what(), Contains("imu.yaml:2:16: error: 'soon' is not a number"));
  CHECK_THAT(parseError("file: a.csv\nheader: maybe\n").what(), Contains("'maybe' is not a boolean"));
  CHECK_THAT(parseError("file: a.csv\ngyro: [a, b]\n").what(), Contains("imu.yaml:2:7: error: expected three columns"));
  CHECK_THAT(parseError("delimiter: comma\n").what(), Contains("imu.yaml:1:1: error: IMU CSV options: missing required key 'file'"));
  CHECK_THAT(parseError("file: a.csv\ngyro: [a, b, c]\nimus: [{index: 0, gyro: [1, 2, 3], accel: [4, 5, 6]}]\n").what(),
             Contains("imu.yaml:2:7: error: gyro cannot be combined with imus"));
  CHECK_THAT(parseError("file: a.csv\nvalidation: {on_gap: ignore}\n").what(), Contains("imu.yaml:2:22: error: on_gap: unknown policy 'ignore'"));
  CHECK_THAT(parseError("file: a.csv\nimus:\n  - {index: 1, gyro: [1, 2, 3], accel: [4, 5, 6]}\n  - {index: 1, gyro: [1, 2, 3], accel: [4, 5, 6]}\n").what(),
             Contains("imu.yaml:4:5: error: IMU index 1 appears twice"));
  CHECK_THAT(parseError("- file: a.csv\n").what(), Contains("must be a YAML map"));
}

TEST_CASE("loadImuCsvOptions reads a list and resolves files next to the YAML file", "[io]") {
  testing::TempFolder folder;
  folder.write("imu_a.csv", "t,gx,gy,gz,ax,ay,az\n0,1,0,0,0,0,0\n");
  const auto yaml = folder.write("imus.yaml", "- {file: imu_a.csv, imu_index: 0}\n- {file: /data/imu_b.csv, imu_index: 1}\n");
  const auto all = loadImuCsvOptions(yaml);
  REQUIRE(all.size() == 2);
  CHECK(all[0].file == folder.path() / "imu_a.csv");
  CHECK(all[1].file == "/data/imu_b.csv");
  ImuCsvReader reader(all[0]);
  CHECK(reader.next()->gyro.x() == 1.0);

  folder.write("broken.yaml", "file: [a.csv\n");
  CHECK_THROWS_AS(loadImuCsvOptions(folder.path() / "broken.yaml"), ConfigError);
  folder.write("typo.yaml", "file: a.csv\n\ntime_unti: ms\n");
  CHECK_THROWS_WITH(loadImuCsvOptions(folder.path() / "typo.yaml"), Contains("typo.yaml:3:1: error"));
}

// The one strict YAML reader of imanav_base (config_node.hpp, config_reader.hpp,
// number_text.hpp) that every YAML file of imanav goes through.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "imanav/base/config_reader.hpp"
#include "imanav/base/number_text.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using Catch::Matchers::Contains;

namespace {

ConfigMap mapOf(const std::string& yaml) { return ConfigMap(ConfigNode::loadString(yaml, "x.yaml"), "test map"); }

template <class F>
ConfigError errorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError thrown");
  throw;
}

}  // namespace

TEST_CASE("yaml reader: one flag grammar, strict numbers and integers", "[io][yaml]") {
  for (const char* yes : {"true", "True", "TRUE", "yes", "Yes", "on", "ON"}) CHECK(*parseFlag(yes).value);
  for (const char* no : {"false", "False", "no", "NO", "off", "Off"}) CHECK_FALSE(*parseFlag(no).value);
  for (const char* bad : {"y", "n", "1", "0", "maybe", ""}) CHECK_FALSE(parseFlag(bad).value);
  CHECK_THAT(parseInteger("9223372036854775808").problem, Contains("out of the int64 range"));
  CHECK_THAT(parseFiniteDouble("1e999").problem, Contains("out of the double range"));

  const ConfigMap map = mapOf("a: 1.5\nb: -3\nc: on\nd: text\ne: 10 deg/h\nf: [1 deg, 2 deg, 0]\ng: {value: [1, 2, 3], unit: mg}\n");
  CHECK(map.number("a") == 1.5);
  CHECK(map.integer("b") == -3);
  CHECK(map.flag("c", false));
  CHECK(map.text("d") == "text");
  CHECK(map.quantity("e", "rad/s") == Approx(10.0 * M_PI / 180.0 / 3600.0));
  CHECK(map.vector3("f", "rad").x() == Approx(M_PI / 180.0));
  CHECK(map.vector3("g", "m/s^2").z() == Approx(3e-3 * 9.80665));
  CHECK(map.number("absent", 7.0) == 7.0);
  CHECK_THAT(errorOf([&] { map.integer("a"); }).what(), Contains("x.yaml:1:4: error: '1.5' is not an integer"));
  CHECK_THAT(errorOf([&] { map.number("e"); }).what(), Contains("x.yaml:5:4: error: '10 deg/h' is not a number"));
  CHECK_THAT(errorOf([&] { map.quantity("e", "m"); }).what(), Contains("x.yaml:5:4"));
  CHECK_THAT(errorOf([&] { map.flag("d", true); }).what(), Contains("'text' is not a boolean"));
  CHECK_THAT(errorOf([&] { map.number("absent"); }).what(), Contains("x.yaml:1:1: error: test map: missing required key 'absent'"));
}

TEST_CASE("yaml reader: unknown and duplicated keys are errors at their line and column", "[io][yaml]") {
  const ConfigError unknown = errorOf([] { mapOf("rate: 1\nsede: 2\n").rejectUnknownKeys({"rate", "seed"}); });
  CHECK(unknown.line() == 2);
  CHECK(unknown.column() == 1);
  CHECK_THAT(unknown.message(), Contains("unknown key 'sede'"));
  CHECK_THAT(unknown.hint(), Contains("did you mean 'seed'"));

  const ConfigError twice = errorOf([] { mapOf("rate: 1\nseed: 2\nrate: 3\n"); });
  CHECK(twice.line() == 3);
  CHECK_THAT(twice.message(), Contains("key 'rate' appears twice"));
  CHECK_THAT(twice.hint(), Contains("x.yaml:1:1"));
}

TEST_CASE("yaml reader: hostile documents are refused with a located error, not a hang", "[io][yaml]") {
  // "Billion laughs": nine levels of ten aliases would expand to 10^9 nodes.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    // Appended, not "a" + std::string&&: GCC 12 warns falsely (-Wrestrict, GCC bug 105329).
    std::string name = "a";
    name += std::to_string(level);
    bomb.append(name).append(": &").append(name).append(" [");
    for (int k = 0; k < 10; ++k) bomb += (k ? ", " : "") + prev;
    bomb += "]\n";
  }
  CHECK_THAT(errorOf([&] { ConfigNode::loadString(bomb, "bomb.yaml"); }).what(),
             Contains("expands to more than 1000000 nodes"));

  std::string deep(300, '[');
  deep += std::string(300, ']');
  CHECK_THAT(errorOf([&] { ConfigNode::loadString("a: " + deep + "\n", "deep.yaml"); }).what(),
             Contains("nests deeper than 256 levels"));

  CHECK_THAT(errorOf([] { ConfigNode::loadFile("/dev/zero"); }).what(), Contains("/dev/zero: error: not a regular file"));
  CHECK_THAT(errorOf([] { ConfigNode::loadFile("/nonexistent/x.yaml"); }).what(), Contains("file not found"));
}

TEST_CASE("yaml reader: the file readers are strict too (meta.yaml, calibration, GNSS simulator)", "[io][yaml]") {
  io::testing::TempFolder folder;
  const auto meta = folder.write("meta.yaml", "format: imanav-dataset\nversion: 1\nimu_count: 1\nimu_count: 2\n");
  CHECK_THAT(errorOf([&] { io::readDatasetMeta(meta); }).what(), Contains("meta.yaml:4:1: error: dataset meta: key 'imu_count' appears twice"));

  const auto mount = folder.write("mount.yaml", "format: imanav-dataset\nversion: 1\nimu_count: 1\n"
                                                "imu_mounts: [{position_b_m: [0, 0, 0], q_bs_wxyz: [1e300, 1e300, 0, 0]}]\n");
  CHECK_THAT(errorOf([&] { io::readDatasetMeta(mount); }).what(), Contains("not a unit quaternion (norm inf)"));

  const auto calibration = folder.write("cal.yaml", "imus:\n  - name: A\n    accel: {}\n    gyro: {}\n    solid: cube\n");
  CHECK_THAT(errorOf([&] { io::loadImuArrayCalibration(calibration.string()); }).what(),
             Contains("cal.yaml:5:5: error: IMU entry: unknown key 'solid'"));
  const auto names = folder.write("names.yaml", "imus:\n  - {name: A, accel: {}, gyro: {}}\n  - {name: A, accel: {}, gyro: {}}\n");
  CHECK_THAT(errorOf([&] { io::loadImuArrayCalibration(names.string()); }).what(), Contains("IMU name 'A' is used twice"));

  const auto gnss = folder.write("gnss.yaml", "rate: 1 Hz\nwith_velocity: perhaps\n");
  CHECK_THAT(errorOf([&] { io::loadGnssSimConfig(gnss.string()); }).what(), Contains("gnss.yaml:2:16: error: 'perhaps' is not a boolean"));
}

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "imanav/base/units.hpp"

using imanav::units::convert;
using imanav::units::parseQuantity;
using imanav::units::UnitError;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST_CASE("units: examples from the brief convert to SI", "[units]") {
  CHECK(parseQuantity("10 deg/h", "rad/s") == Approx(10 * kDeg / 3600).epsilon(1e-14));
  CHECK(parseQuantity("0.5 deg/sqrt(h)", "rad/sqrt(s)") == Approx(0.5 * kDeg / 60).epsilon(1e-14));
  CHECK(parseQuantity("2 mg", "m/s^2") == Approx(2e-3 * 9.80665).epsilon(1e-14));
  CHECK(parseQuantity("9.80665 m/s^2", "m/s^2") == 9.80665);
  CHECK(parseQuantity("1 g", "m/s^2") == 9.80665);
  CHECK(parseQuantity("100 Hz", "Hz") == 100.0);
  CHECK(parseQuantity("300 ug/sqrt(Hz)", "m/s/sqrt(s)") == Approx(300e-6 * 9.80665).epsilon(1e-14));
  CHECK(parseQuantity("0.01 deg", "rad") == Approx(0.01 * kDeg).epsilon(1e-14));
  CHECK(parseQuantity("50 ppm", "1") == Approx(50e-6).epsilon(1e-14));
  CHECK(parseQuantity("3", "m") == 3.0);
  CHECK(parseQuantity("1e-3 rad/s", "rad/s") == 1e-3);
}

TEST_CASE("units: random-walk and rate units", "[units]") {
  CHECK(parseQuantity("0.1 m/s/sqrt(h)", "m/s/sqrt(s)") == Approx(0.1 / 60).epsilon(1e-14));
  CHECK(parseQuantity("6 deg/h/sqrt(Hz)", "rad/sqrt(s)") == Approx(6 * kDeg / 3600).epsilon(1e-14));
  CHECK(parseQuantity("36 deg/h/sqrt(h)", "rad/s/sqrt(s)") == Approx(36 * kDeg / 3600 / 60).epsilon(1e-14));
  CHECK(parseQuantity("60 ug/sqrt(s)", "m/s^2/sqrt(s)") == Approx(60e-6 * 9.80665).epsilon(1e-14));
  CHECK(parseQuantity("2 %", "1") == Approx(0.02).epsilon(1e-14));
  CHECK(parseQuantity("5 min", "s") == 300.0);
  CHECK(parseQuantity("1 kHz", "Hz") == 1000.0);
  CHECK(parseQuantity("-2.5 deg/s^2", "rad/s^2") == Approx(-2.5 * kDeg).epsilon(1e-14));
  CHECK(parseQuantity("3 km", "m") == 3000.0);
  CHECK(parseQuantity("100 dph", "rad/s") == Approx(100 * kDeg / 3600).epsilon(1e-14));
  CHECK(parseQuantity("  7 (m/s)^2 / m ", "m/s^2") == 7.0);
  CHECK(convert(1.0, "deg/s", "rad/s") == Approx(kDeg).epsilon(1e-14));
  CHECK(parseQuantity("25 \u00b5g/sqrt(Hz)", "m/s/sqrt(s)") == Approx(25e-6 * 9.80665).epsilon(1e-14));
  CHECK(parseQuantity("3 \u00b0/h", "rad/s") == Approx(3 * kDeg / 3600).epsilon(1e-14));
  CHECK(convert(1.0, "", "rad/s") == 1.0);
}

TEST_CASE("units: gravimetric Gal, mGal, uGal (1 Gal = 0.01 m/s^2)", "[units]") {
  CHECK(parseQuantity("1 Gal", "m/s^2") == Approx(0.01).epsilon(1e-15));
  CHECK(parseQuantity("250 mGal", "m/s^2") == Approx(2.5e-3).epsilon(1e-14));
  CHECK(parseQuantity("30 uGal", "m/s^2") == Approx(3e-7).epsilon(1e-14));
  CHECK(parseQuantity("30 \u00b5Gal", "m/s^2") == Approx(3e-7).epsilon(1e-14));
  CHECK(parseQuantity("30 \u03bcGal", "m/s^2") == Approx(3e-7).epsilon(1e-14));
  CHECK(parseQuantity("100 mGal", "g") == Approx(1e-3 / 9.80665).epsilon(1e-14));
  CHECK(parseQuantity("50 uGal/sqrt(Hz)", "m/s/sqrt(s)") == Approx(5e-7).epsilon(1e-14));
  CHECK_THROWS_AS(parseQuantity("1 Gal", "m/s"), UnitError);
  CHECK_THROWS_AS(parseQuantity("1 gal", "m/s^2"), UnitError);
}

TEST_CASE("units: IMU data-sheet units (random walks, bias instability, correlation time)", "[units]") {
  CHECK(parseQuantity("0.15 deg/sqrt(h)", "rad/sqrt(s)") == Approx(0.15 * kDeg / 60).epsilon(1e-14));
  CHECK(parseQuantity("0.03 m/s/sqrt(h)", "m/s/sqrt(s)") == Approx(0.03 / 60).epsilon(1e-14));
  CHECK(parseQuantity("2.5 deg/h", "rad/s") == Approx(2.5 * kDeg / 3600).epsilon(1e-14));
  CHECK(parseQuantity("1 h", "s") == 3600.0);
  CHECK(parseQuantity("0.5 hr", "s") == 1800.0);
  CHECK_THROWS_AS(parseQuantity("1 h", "rad/s"), UnitError);
}

TEST_CASE("units: dimension mismatch and unknown units throw with a helpful message", "[units]") {
  CHECK_THROWS_AS(parseQuantity("10 deg/h", "m/s^2"), UnitError);
  CHECK_THROWS_AS(parseQuantity("100 Hz", "rad/s"), UnitError);
  CHECK_THROWS_AS(parseQuantity("0.5 deg/h", "rad/sqrt(s)"), UnitError);
  CHECK_THROWS_AS(parseQuantity("1 furlong", "m"), UnitError);
  CHECK_THROWS_AS(parseQuantity("abc", "m"), UnitError);
  CHECK_THROWS_AS(parseQuantity("3 m/", "m"), UnitError);
  CHECK_THROWS_AS(parseQuantity("nan m", "m"), UnitError);
  try {
    parseQuantity("2 parsec", "m");
    FAIL("no throw");
  } catch (const UnitError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("parsec") != std::string::npos);
    CHECK(msg.find("deg") != std::string::npos);
    CHECK(msg.find("ppm") != std::string::npos);
  }
  try {
    parseQuantity("2 mg", "rad/s");
    FAIL("no throw");
  } catch (const UnitError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("mg") != std::string::npos);
    CHECK(msg.find("rad/s") != std::string::npos);
  }
  static_assert(std::is_base_of_v<std::runtime_error, UnitError>);
}

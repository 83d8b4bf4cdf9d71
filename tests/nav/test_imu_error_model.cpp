#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "imanav/io/nav_yaml.hpp"
#include "imanav/base/config_error.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/imu_noise.hpp"

using imanav::GaussianRng;
using namespace imanav::io;
using namespace imanav::nav;
using imanav::ConfigError;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string table1Path() { return std::string(IMANAV_SOURCE_DIR) + "/configs/calibration/paper-table1.yaml"; }
std::string noisePath() { return std::string(IMANAV_SOURCE_DIR) + "/configs/calibration/mems-noise.yaml"; }

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("imanav_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

ImuMeasurement sample(const Vector3d& w, const Vector3d& f) {
  ImuMeasurement m;
  m.gyro = w;
  m.accel = f;
  return m;
}

}  // namespace

TEST_CASE("imu errors: the paper's [dA] matrix is minus the skew of dA", "[imu_errors]") {
  const Vector3d d(1e-3, -2e-3, 3e-3);
  CHECK((nonOrthogonalityMatrix(d) + skew(d)).norm() == 0.0);
  Matrix3d expected;
  expected << 0, 3e-3, 2e-3, -3e-3, 0, 1e-3, -2e-3, -1e-3, 0;
  CHECK((nonOrthogonalityMatrix(d) - expected).norm() == 0.0);
}

TEST_CASE("imu errors: Table 1 loads with units and anchors", "[imu_errors]") {
  const ImuArrayCalibration cal = loadImuArrayCalibration(table1Path());
  REQUIRE(cal.imus.size() == 5);
  CHECK(cal.reference_imu == 0);
  CHECK(cal.names[4] == "IMU4");
  const auto& imu0 = cal.imus[0];
  CHECK(imu0.accel.scale.x() == 0.997512);
  CHECK(imu0.accel.bias.y() == 0.325302);
  CHECK(imu0.accel.nonorthogonality.z() == -0.00534);
  CHECK(imu0.accel.misalignment.norm() == 0.0);
  CHECK(imu0.gyro.bias.x() == Approx(-0.50962 * kDeg).epsilon(1e-14));
  CHECK(cal.imus[2].gyro.bias.x() == Approx(1.385679 * kDeg).epsilon(1e-14));
  CHECK(cal.imus[1].accel.nonorthogonality.x() == -3.09e-05);
  CHECK(cal.imus[4].accel.misalignment.z() == 0.000744);
  for (const auto& e : cal.imus) {
    CHECK(e.gyro.scale == e.accel.scale);
    CHECK(e.gyro.nonorthogonality == e.accel.nonorthogonality);
    CHECK(e.gyro.misalignment == e.accel.misalignment);
    CHECK(e.rotation_from_reference == Matrix3d::Identity());
  }
}

TEST_CASE("imu errors: calibration is the exact inverse of the forward model", "[imu_errors]") {
  ImuArrayCalibration cal = loadImuArrayCalibration(table1Path());
  cal.imus[3].rotation_from_reference = dcmFromEuler({90 * kDeg, 0, 180 * kDeg}).transpose();
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n01;
  for (const auto& e : cal.imus) {
    const ImuCalibrator calibrator(e);
    for (int i = 0; i < 50; ++i) {
      const ImuMeasurement truth = sample(Vector3d(n01(rng), n01(rng), n01(rng)),
                                          10 * Vector3d(n01(rng), n01(rng), n01(rng)));
      const ImuMeasurement raw = applyDeterministicErrors(truth, e);
      CHECK((raw.accel - truth.accel).norm() > 1e-3);  // the errors are really applied
      const ImuMeasurement back = calibrator.apply(raw);
      CHECK((back.accel - truth.accel).norm() < 1e-13 * (1 + truth.accel.norm()));
      CHECK((back.gyro - truth.gyro).norm() < 1e-13 * (1 + truth.gyro.norm()));
    }
  }
}

TEST_CASE("imu errors: first order of eq. (1) is I + dK + [dA] - [xi x]", "[imu_errors]") {
  const ImuArrayCalibration cal = loadImuArrayCalibration(table1Path());
  const SensorTriadErrors& t = cal.imus[2].accel;
  const Matrix3d M = triadMatrix(t, Matrix3d::Identity());
  const Matrix3d first = Matrix3d::Identity() + Matrix3d((t.scale - Vector3d::Ones()).asDiagonal()) +
                         nonOrthogonalityMatrix(t.nonorthogonality) - skew(t.misalignment);
  // Second-order products of ~1e-2 and ~5e-3 terms.
  CHECK((M - first).cwiseAbs().maxCoeff() < 1e-4);
  CHECK((M - first).cwiseAbs().maxCoeff() > 1e-7);
}

TEST_CASE("imu errors: residual after an imperfect calibration", "[imu_errors]") {
  const ImuArrayCalibration cal = loadImuArrayCalibration(table1Path());
  const ImuDeterministicErrors truth = cal.imus[1];
  CHECK(residualAfterCalibration(truth, truth).accel_matrix.norm() < 1e-15);
  CHECK(residualAfterCalibration(truth, truth).gyro_bias.norm() == 0.0);
  ImuDeterministicErrors est = truth;
  est.accel.bias += Vector3d(0.01, -0.02, 0.03);
  est.gyro.scale.y() += 1e-3;
  est.accel.misalignment.z() += 2e-3;
  const SensorErrorResidual r = residualAfterCalibration(truth, est);
  const ImuCalibrator calibrator(est);
  const ImuMeasurement u = sample(Vector3d(0.3, -0.2, 0.5), Vector3d(1, 2, 9.8));
  const ImuMeasurement corrected = calibrator.apply(applyDeterministicErrors(u, truth));
  CHECK((corrected.accel - ((Matrix3d::Identity() + r.accel_matrix) * u.accel + r.accel_bias)).norm() < 1e-13);
  CHECK((corrected.gyro - ((Matrix3d::Identity() + r.gyro_matrix) * u.gyro + r.gyro_bias)).norm() < 1e-14);
  CHECK(r.accel_bias.norm() > 1e-2);
}

TEST_CASE("imu noise: white noise, Gauss-Markov and random walk statistics", "[imu_noise]") {
  // Statistics over many samples / independent seeds with bounds of >= 5
  // standard errors of the estimator, so no particular seed is needed.
  const double dt = 0.01;
  SECTION("white noise sigma = N / sqrt(dt)") {
    TriadNoise m;
    m.white = 0.3 * kDeg / 60.0;
    TriadNoiseProcess p(m);
    GaussianRng rng(42);
    const int n = 200000;
    Vector3d sum = Vector3d::Zero(), sum2 = Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      const Vector3d y = p.apply(Vector3d::Zero(), dt, rng);
      sum += y;
      sum2 += y.cwiseProduct(y);
    }
    const double expected = m.white / std::sqrt(dt);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(sum(i) / n) < 5 * expected / std::sqrt(n));
      CHECK(std::sqrt(sum2(i) / n) == Approx(expected).epsilon(5 * 0.0016));  // std err of sigma: 1/sqrt(2n)
    }
  }
  SECTION("Gauss-Markov: stationary sigma and correlation e^-1 at tau; random walk variance K^2 T") {
    TriadNoise m;
    m.bias_instability = 1e-4;
    m.bias_correlation_time = 2.0;
    m.random_walk = 1e-5;
    const int runs = 2000;
    const int lag = static_cast<int>(m.bias_correlation_time / dt);
    double s00 = 0, s11 = 0, s01 = 0, rw2 = 0;
    for (int r = 0; r < runs; ++r) {
      TriadNoiseProcess p(m);
      GaussianRng rng(1000 + r);
      p.apply(Vector3d::Zero(), dt, rng);
      const double b0 = p.markovBias().x();
      for (int k = 0; k < lag; ++k) p.apply(Vector3d::Zero(), dt, rng);
      const double b1 = p.markovBias().x();
      s00 += b0 * b0;
      s11 += b1 * b1;
      s01 += b0 * b1;
      rw2 += p.randomWalkBias().x() * p.randomWalkBias().x();
    }
    // Std errors with 2000 runs: variance ~3.2 %, correlation ~0.02.
    CHECK(s00 / runs == Approx(1e-8).epsilon(0.16));
    CHECK(s11 / runs == Approx(1e-8).epsilon(0.16));
    CHECK(s01 / std::sqrt(s00 * s11) == Approx(std::exp(-1.0)).margin(0.1));
    CHECK(rw2 / runs == Approx(1e-10 * lag * dt).epsilon(0.16));
  }
}

TEST_CASE("imu noise: saturation and quantization with carried residual", "[imu_noise]") {
  const double dt = 0.01;
  GaussianRng rng(1);
  TriadNoise sat;
  sat.range = 5.0;
  TriadNoiseProcess clip(sat);
  const Vector3d clipped = clip.apply(Vector3d(7.0, -9.0, 1.0), dt, rng);
  CHECK(clipped == Vector3d(5.0, -5.0, 1.0));

  TriadNoise quant;
  quant.quantization = 1e-4;
  TriadNoiseProcess p(quant);
  Vector3d sum_true = Vector3d::Zero(), sum_out = Vector3d::Zero();
  double max_sample_error = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vector3d u(0.01234 + 1e-4 * k, -0.0031, 0.00005);
    const Vector3d y = p.apply(u, dt, rng);
    for (int i = 0; i < 3; ++i) {
      const double steps = y(i) * dt / quant.quantization;
      CHECK(std::abs(steps - std::round(steps)) < 1e-6);
    }
    max_sample_error = std::max(max_sample_error, ((y - u) * dt).cwiseAbs().maxCoeff());
    sum_true += u * dt;
    sum_out += y * dt;
    // The integrated output never departs from the integrated input by more
    // than half a quantum.
    REQUIRE((sum_out - sum_true).cwiseAbs().maxCoeff() <= 0.5 * quant.quantization * (1 + 1e-9));
  }
  CHECK(max_sample_error > 0.2 * quant.quantization);  // quantization really acts per sample
}

TEST_CASE("imu noise: same seed, same data; another seed, other data", "[imu_noise]") {
  const ImuArrayCalibration cal = loadImuArrayCalibration(table1Path());
  const ImuNoiseModel noise = loadImuNoiseModel(noisePath());
  ImuSimulator a(cal.imus[0], noise, 7), b(cal.imus[0], noise, 7), c(cal.imus[0], noise, 8);
  const ImuMeasurement truth = sample(Vector3d(0.01, 0.02, -0.01), Vector3d(0.1, 0.2, 9.8));
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const ImuMeasurement ya = a.apply(truth, 0.01), yb = b.apply(truth, 0.01), yc = c.apply(truth, 0.01);
    CHECK(ya.gyro == yb.gyro);
    CHECK(ya.accel == yb.accel);
    differs = differs || ya.gyro != yc.gyro;
  }
  CHECK(differs);
}

TEST_CASE("imu config: noise model file and its units", "[imu_config]") {
  const ImuNoiseModel m = loadImuNoiseModel(noisePath());
  CHECK(m.gyro.white == Approx(0.3 * kDeg / 60).epsilon(1e-12));
  CHECK(m.gyro.bias_instability == Approx(10 * kDeg / 3600).epsilon(1e-12));
  CHECK(m.gyro.bias_correlation_time == 300.0);
  CHECK(m.accel.white == Approx(0.1 / 60).epsilon(1e-12));
  CHECK(m.accel.bias_instability == Approx(0.1e-3 * 9.80665).epsilon(1e-12));
  CHECK(m.accel.range == Approx(16 * 9.80665).epsilon(1e-12));
  CHECK(m.accel.random_walk == Approx(0.03 / 60 / 3600).epsilon(1e-12));
}

TEST_CASE("imu config: rotation from the reference IMU", "[imu_config]") {
  // IMU 1 is mounted with its axes yawed 90 deg (clockwise, eq. 4) from the
  // reference: its y axis points along the reference x axis.
  const std::string path = writeTemp("rotation.yaml",
                                     "reference_imu: 1\n"
                                     "imus:\n"
                                     "  - {accel: {}, gyro: {}}\n"
                                     "  - accel: {}\n"
                                     "    gyro: {}\n"
                                     "    rotation_from_reference: {value: [90, 0, 0], unit: deg}\n");
  const ImuArrayCalibration cal = loadImuArrayCalibration(path);
  CHECK(cal.reference_imu == 1);
  CHECK(cal.imus[0].rotation_from_reference == Matrix3d::Identity());
  const Matrix3d& R = cal.imus[1].rotation_from_reference;
  CHECK((R * Vector3d::UnitX() - Vector3d::UnitY()).norm() < 1e-15);
  CHECK((R * Vector3d::UnitZ() - Vector3d::UnitZ()).norm() < 1e-15);
  const ImuMeasurement raw = applyDeterministicErrors(sample(Vector3d(0.1, 0, 0), Vector3d(0, 0, 9.8)), cal.imus[1]);
  CHECK(raw.gyro.y() == Approx(0.1));
  CHECK(ImuCalibrator(cal.imus[1]).apply(raw).gyro.x() == Approx(0.1));
}

TEST_CASE("imu config: errors name file:line:column", "[imu_config]") {
  const std::string bad_unit = writeTemp("bad_unit.yaml",
                                         "gyro:\n"
                                         "  angle_random_walk: 0.3 deg/h\n");
  try {
    loadImuNoiseModel(bad_unit);
    FAIL("no throw");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find(bad_unit + ":2:22") != std::string::npos);
    CHECK(msg.find("deg/h") != std::string::npos);
  }
  const std::string unknown = writeTemp("unknown.yaml",
                                        "imus:\n"
                                        "  - accel: {bias: {value: [1, 2, 3], unit: m/s^2}}\n"
                                        "    gyro: {bias: [1 deg/s, 2 furlong, 0]}\n");
  try {
    loadImuArrayCalibration(unknown);
    FAIL("no throw");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find(unknown + ":3:28") != std::string::npos);
    CHECK(msg.find("furlong") != std::string::npos);
  }
  const std::string missing = writeTemp("missing.yaml", "imus:\n  - accel: {}\n");
  try {
    loadImuArrayCalibration(missing);
    FAIL("no throw");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find(missing + ":2:5") != std::string::npos);
    CHECK(msg.find("gyro") != std::string::npos);
  }
  const std::string syntax = writeTemp("syntax.yaml", "gyro: [1, 2\n");
  CHECK_THROWS_AS(loadImuNoiseModel(syntax), ConfigError);
  CHECK_THROWS_AS(loadImuNoiseModel("/nonexistent/imanav.yaml"), ConfigError);
}

TEST_CASE("gaussian: hand-written Box-Muller is standard normal and reproducible", "[imu_noise]") {
  GaussianRng a(3), b(3);
  double s = 0, s2 = 0, s4 = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x = a();
    REQUIRE(x == b());
    s += x;
    s2 += x * x;
    s4 += x * x * x * x;
  }
  CHECK(std::abs(s / n) < 5 / std::sqrt(n));
  CHECK(s2 / n == Approx(1.0).epsilon(5 * std::sqrt(2.0 / n)));
  CHECK(s4 / n == Approx(3.0).epsilon(5 * std::sqrt(96.0 / n) / 3));
}

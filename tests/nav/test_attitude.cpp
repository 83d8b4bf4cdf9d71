#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "imanav/nav/attitude.hpp"

using namespace imanav::nav;
using Eigen::AngleAxisd;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST_CASE("attitude: eq. (4) matrix equals Rz(-yaw) Rx(pitch) Ry(roll)", "[attitude]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.1, 3.1), up(-1.5, 1.5);
  for (int i = 0; i < 100; ++i) {
    const EulerAngles e{u(rng), up(rng), u(rng)};
    const Eigen::Matrix3d ref = (AngleAxisd(-e.yaw, Vector3d::UnitZ()) * AngleAxisd(e.pitch, Vector3d::UnitX()) *
                                 AngleAxisd(e.roll, Vector3d::UnitY()))
                                    .toRotationMatrix();
    const Eigen::Matrix3d c = dcmFromEuler(e);
    CHECK((c - ref).norm() < 1e-14);
    CHECK((c * c.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    const EulerAngles back = eulerFromDcm(c);
    CHECK(wrapAngle(back.yaw - e.yaw) == Approx(0).margin(1e-12));
    CHECK(back.pitch == Approx(e.pitch).margin(1e-12));
    CHECK(wrapAngle(back.roll - e.roll) == Approx(0).margin(1e-12));
    const EulerAngles qb = eulerFromQuat(quatFromEuler(e));
    CHECK(wrapAngle(qb.yaw - e.yaw) == Approx(0).margin(1e-12));
  }
}

TEST_CASE("attitude: sign conventions (ENU / Right-Forward-Up body)", "[attitude]") {
  // Heading east: the nose (body y) points east.
  Vector3d nose = dcmFromEuler({90 * kDeg, 0, 0}) * Vector3d::UnitY();
  CHECK((nose - Vector3d(1, 0, 0)).norm() < 1e-15);
  // Positive pitch raises the nose.
  nose = dcmFromEuler({0, 10 * kDeg, 0}) * Vector3d::UnitY();
  CHECK(nose.z() == Approx(std::sin(10 * kDeg)));
  // Positive roll lowers the right wing (body x).
  const Vector3d wing = dcmFromEuler({0, 0, 20 * kDeg}) * Vector3d::UnitX();
  CHECK(wing.z() == Approx(-std::sin(20 * kDeg)));
  // Heading 30 deg: nose has a positive east component.
  nose = dcmFromEuler({30 * kDeg, 0, 0}) * Vector3d::UnitY();
  CHECK(nose.x() == Approx(0.5));
  CHECK(nose.y() == Approx(std::sqrt(3) / 2));
}

TEST_CASE("attitude: gimbal lock returns a consistent decomposition", "[attitude]") {
  const Eigen::Matrix3d c = dcmFromEuler({0.3, std::numbers::pi / 2, 0.2});
  const EulerAngles e = eulerFromDcm(c);
  CHECK((dcmFromEuler(e) - c).norm() < 1e-9);
}

TEST_CASE("attitude: rotation vector <-> quaternion", "[attitude]") {
  const std::array<Vector3d, 5> vs{Vector3d(0.1, -0.2, 0.3), Vector3d(1e-9, 2e-9, -1e-9), Vector3d::Zero(),
                                   Vector3d(2.0, 1.0, -1.5), Vector3d(3e-7, 0, 0)};
  for (const auto& v : vs) {
    const Eigen::Quaterniond q = quatFromRotationVector(v);
    CHECK(std::abs(q.norm() - 1.0) < 1e-15);
    if (v.norm() > 0) {
      const Eigen::Quaterniond ref(AngleAxisd(v.norm(), v.normalized()));
      CHECK(q.angularDistance(ref) < 1e-14);
    }
    CHECK((rotationVectorFromQuat(q) - v).norm() < 1e-14 * (1 + v.norm()));
  }
  CHECK(wrapAngle(3 * std::numbers::pi) == Approx(std::numbers::pi));
  CHECK(wrapAngle(-std::numbers::pi) == Approx(std::numbers::pi));
}

TEST_CASE("attitude: attitudeError follows the eq. (2) convention", "[attitude]") {
  const Eigen::Quaterniond q_true = quatFromEuler({0.4, 0.1, -0.2});
  const Vector3d phi(1e-3, -2e-3, 5e-4);
  // Estimate: C_est = exp(-[phi x]) C_true.
  const Eigen::Quaterniond q_est = quatFromRotationVector(-phi) * q_true;
  CHECK((attitudeError(q_est, q_true) - phi).norm() < 1e-15);
  const Eigen::Matrix3d c_est = q_est.toRotationMatrix();
  const Eigen::Matrix3d approx = (Eigen::Matrix3d::Identity() - skew(phi)) * q_true.toRotationMatrix();
  CHECK((c_est - approx).norm() < 1e-5);
  CHECK((skew(phi) * Vector3d(1, 2, 3) - phi.cross(Vector3d(1, 2, 3))).norm() == 0.0);
}

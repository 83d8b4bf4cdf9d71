// Gyroscope calibration of one IMU (eq. 1, gyro part):
//  - static positions: w_p = M (w_v u_p) + eps + v, w_v the vertical earth
//    rate (the horizontal part depends on the unknown heading: not modelled,
//    it enters as noise);
//  - rotations p -> q: integrate the calibrated rate M^-1 (w - eps) - w_v u(t)
//    into R = C_{b_q}^{b_p} and match the accelerometer-derived gravity
//    directions, u_q = R^T u_p (2 residuals, projected on the tangent plane).
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "detail.hpp"
#include "imanav/nav/attitude.hpp"

namespace imanav::calibration::detail {

using Eigen::Vector3d;

namespace {

Eigen::Matrix<double, 3, 2> tangentOf(const Vector3d& u) {
  const Vector3d a = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> t;
  t.col(0) = u.cross(a).normalized();
  t.col(1) = u.cross(t.col(0));
  return t;
}

// Gravity-opposite direction after the rotation, in the final body frame.
Vector3d rotateUp(const GyroRun& run, const Vector3d& up0, const Eigen::Matrix3d& m_inv, const Vector3d& eps,
                  double w_v) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // C_b(t)^b_p
  for (std::size_t i = 0; i < run.w.size(); ++i) {
    const Vector3d u = q.conjugate() * up0;
    const Vector3d w = m_inv * (run.w[i] - eps) - w_v * u;
    q = (q * nav::quatFromRotationVector(w * run.dt[i])).normalized();
  }
  return q.conjugate() * up0;
}

}  // namespace

GyroFit fitGyroscope(int j, const std::vector<const StaticStats*>& pos, const std::vector<Vector3d>& up,
                     const std::vector<Rotation>& rot, double dir_sigma, double arw, const EarthRate& earth) {
  const int np = static_cast<int>(pos.size()), nr = static_cast<int>(rot.size());
  std::vector<double> s_static(np), s_rot(nr);
  for (int p = 0; p < np; ++p) {
    const double white = pos[p]->gyro_sigma[j] / std::sqrt(static_cast<double>(pos[p]->samples[j]));
    s_static[p] = std::sqrt(white * white + earth.unmodelled * earth.unmodelled);
  }
  std::vector<Eigen::Matrix<double, 3, 2>> tan;
  for (int r = 0; r < nr; ++r) {
    double t = 0.0;
    for (double d : rot[r].run.dt) t += d;
    s_rot[r] = std::sqrt(2.0 * dir_sigma * dir_sigma + arw * arw * t + std::pow(earth.unmodelled * t, 2));
    tan.push_back(tangentOf(up[rot[r].to]));
  }
  const Residuals f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const Eigen::Matrix3d m = triadModel(x.segment<3>(0), x.segment<3>(3));
    const Vector3d eps = x.segment<3>(6);
    for (int p = 0; p < np; ++p) r.segment<3>(3 * p) = (pos[p]->gyro[j] - m * (earth.vertical * up[p]) - eps) / s_static[p];
    const Eigen::Matrix3d m_inv = m.inverse();
    for (int k = 0; k < nr; ++k) {
      const Vector3d u = rotateUp(rot[k].run, up[rot[k].from], m_inv, eps, earth.vertical);
      r.segment<2>(3 * np + 2 * k) = tan[k].transpose() * (up[rot[k].to] - u) / s_rot[k];
    }
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(9);
  x0.segment<3>(0).setOnes();
  for (const StaticStats* p : pos) x0.segment<3>(6) += p->gyro[j] / np;
  const int m = 3 * np + 2 * nr;
  const LsqResult sol = solveLsq(m, f, x0);
  if (!sol.x.allFinite()) throw CalibrationError("gyroscope fit of IMU" + std::to_string(j) + " diverged");

  GyroFit out;
  out.k = sol.x.segment<3>(0);
  out.theta = sol.x.segment<3>(3);
  out.bias = sol.x.segment<3>(6);
  out.sigma = std::sqrt(sol.sigma2);
  const Eigen::VectorXd d = sol.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  out.std.scale = d.segment<3>(0);
  out.std.rotation = d.segment<3>(3);
  out.std.bias = d.segment<3>(6);
  Eigen::VectorXd r(m);
  f(sol.x, r);
  for (int p = 0; p < np; ++p) {
    out.static_normalized.push_back(r.segment<3>(3 * p).norm() / std::sqrt(3.0));
    out.static_rms.push_back(out.static_normalized.back() * s_static[p]);
  }
  for (int k = 0; k < nr; ++k) {
    out.rotation_normalized.push_back(r.segment<2>(3 * np + 2 * k).norm() / std::sqrt(2.0));
    out.rotation_rms.push_back(out.rotation_normalized.back() * s_rot[k]);
  }
  return out;
}

}  // namespace imanav::calibration::detail

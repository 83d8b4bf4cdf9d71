// Gyroscope calibration of one IMU (eq. 1, gyro part):
//  - static positions: w_p = M e_p + eps + v, M = diag(k)(I - [theta x]) R
//    (R the coarse mounting, fixed), e_p the earth rate in the body
//    frame: its vertical part w_v u_p, and (latitude known) its horizontal
//    part of known magnitude whose heading is one unknown angle per chain of
//    positions joined by rotations, carried from one position to the next by
//    the integrated rotation (EarthRate in detail.hpp). Without the latitude
//    the earth rate enters as noise;
//  - rotations p -> q: integrate the calibrated rate M^-1 (w - eps) - e(t)
//    into R = C_{b_q}^{b_p} and match the accelerometer-derived gravity
//    directions, u_q = R^T u_p (2 residuals, projected on the tangent plane).
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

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

// Integrates a rotation from position p: returns q = C_{b_q}^{b_p}. e0 is the
// earth rate in b_p (constant in the level frame).
Eigen::Quaterniond integrate(const GyroRun& run, const Eigen::Matrix3d& m_inv, const Vector3d& eps, const Vector3d& e0) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // C_b(t)^b_p
  for (std::size_t i = 0; i < run.w.size(); ++i) {
    const Vector3d w = m_inv * (run.w[i] - eps) - q.conjugate() * e0;
    q = (q * nav::quatFromRotationVector(w * run.dt[i])).normalized();
  }
  return q;
}

// Earth rate in the body frame at a position: vertical part along up, the
// horizontal part h (any vector, its component orthogonal to up is used).
Vector3d earthAt(const EarthRate& e, const Vector3d& up, const Vector3d& h) {
  const Vector3d hor = h - h.dot(up) * up;
  const double n = hor.norm();
  return e.vertical * up + (n > 0.0 ? Vector3d(e.horizontal / n * hor) : Vector3d::Zero());
}

}  // namespace

GyroFit fitGyroscope(int j, const std::vector<const StaticStats*>& pos, const std::vector<Vector3d>& up,
                     const std::vector<Rotation>& rot, double dir_sigma, double arw, const EarthRate& earth,
                     const Eigen::Matrix3d& mounting) {
  const int np = static_cast<int>(pos.size()), nr = static_cast<int>(rot.size());
  const double unmodelled = earth.known ? 0.0 : earth.unmodelled;
  std::vector<double> s_static(np), s_rot(nr);
  for (int p = 0; p < np; ++p) {
    const double white = pos[p]->gyro_sigma[j] / std::sqrt(static_cast<double>(pos[p]->samples[j]));
    s_static[p] = std::sqrt(white * white + unmodelled * unmodelled);
  }
  std::vector<Eigen::Matrix<double, 3, 2>> tan;
  std::vector<int> from(np, -1);  // rotation leaving each position
  for (int r = 0; r < nr; ++r) {
    double t = 0.0;
    for (double d : rot[r].run.dt) t += d;
    s_rot[r] = std::sqrt(2.0 * dir_sigma * dir_sigma + arw * arw * t + std::pow(unmodelled * t, 2));
    tan.push_back(tangentOf(up[rot[r].to]));
    from[rot[r].from] = r;
  }
  // Chains of positions joined by rotations: one heading angle each.
  std::vector<int> chain(np, 0);
  int chains = 0;
  for (int p = 0; p < np; ++p) chain[p] = (p > 0 && from[p - 1] >= 0) ? chain[p - 1] : chains++;
  const int headings = earth.known ? chains : 0;

  // Earth rate per position and the gravity direction after each rotation
  // (in the final body frame) for a parameter vector; headings after the 9
  // triad parameters.
  const auto propagate = [&](const Eigen::Matrix3d& m_inv, const Vector3d& eps, const Eigen::VectorXd& psi,
                             std::vector<Vector3d>& e, std::vector<Vector3d>& u) {
    for (int p = 0; p < np; ++p) {
      if (!earth.known) {
        e[p] = earth.vertical * up[p];
      } else if (p == 0 || from[p - 1] < 0) {
        const Eigen::Matrix<double, 3, 2> t = tangentOf(up[p]);
        e[p] = earthAt(earth, up[p], t.col(0) * std::cos(psi(chain[p])) + t.col(1) * std::sin(psi(chain[p])));
      } else {
        e[p] = earthAt(earth, up[p], e[p]);  // e[p] holds the carried rate, see below
      }
      if (from[p] >= 0) {
        const Eigen::Quaterniond q = integrate(rot[from[p]].run, m_inv, eps, e[p]).conjugate();
        u[from[p]] = q * up[p];
        if (p + 1 < np) e[p + 1] = q * e[p];
      }
    }
  };
  std::vector<Vector3d> e(np), u(nr);
  const Residuals f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const Eigen::Matrix3d m = triadModel(x.segment<3>(0), x.segment<3>(3)) * mounting;
    const Vector3d eps = x.segment<3>(6);
    propagate(m.inverse(), eps, x.tail(headings), e, u);
    for (int p = 0; p < np; ++p) r.segment<3>(3 * p) = (pos[p]->gyro[j] - m * e[p] - eps) / s_static[p];
    for (int k = 0; k < nr; ++k) r.segment<2>(3 * np + 2 * k) = tan[k].transpose() * (up[rot[k].to] - u[k]) / s_rot[k];
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(9 + headings);
  x0.segment<3>(0).setOnes();
  for (const StaticStats* p : pos) x0.segment<3>(6) += p->gyro[j] / np;
  if (headings > 0) {
    // Start each heading at the best of 36 on the uncalibrated rates, the
    // bias taken as the chain's mean static rate less the earth rate.
    Eigen::VectorXd psi = Eigen::VectorXd::Zero(headings), best = Eigen::VectorXd::Constant(headings, 1e300);
    for (int step = 0; step < 36; ++step) {
      psi.setConstant(step * M_PI / 18.0);
      propagate(mounting.transpose(), x0.segment<3>(6), psi, e, u);
      std::vector<Vector3d> mean(chains, Vector3d::Zero());
      std::vector<int> count(chains, 0);
      for (int p = 0; p < np; ++p) {
        mean[chain[p]] += pos[p]->gyro[j] - mounting * e[p];
        ++count[chain[p]];
      }
      Eigen::VectorXd cost = Eigen::VectorXd::Zero(chains);
      for (int p = 0; p < np; ++p) {
        cost(chain[p]) += (pos[p]->gyro[j] - mounting * e[p] - mean[chain[p]] / count[chain[p]]).squaredNorm();
      }
      for (int c = 0; c < chains; ++c) {
        if (cost(c) < best(c)) {
          best(c) = cost(c);
          x0(9 + c) = psi(c);
        }
      }
    }
  }
  // Variance groups: the static means, the rotations.
  ResidualLayout layout;
  layout.lags = serialLags(np);
  for (int p = 0; p < np; ++p) layout.epoch.insert(layout.epoch.end(), 3, p);
  layout.group.assign(3 * np, 0);
  for (int k = 0; k < nr; ++k) layout.epoch.insert(layout.epoch.end(), 2, rot[k].from);
  layout.group.resize(3 * np + 2 * nr, 1);
  const int m = 3 * np + 2 * nr;
  const LsqResult sol = solveLsq(m, f, x0, &layout);
  if (!sol.x.allFinite()) throw CalibrationError("gyroscope fit of IMU" + std::to_string(j) + " diverged");

  GyroFit out;
  out.k = sol.x.segment<3>(0);
  out.theta = sol.x.segment<3>(3);
  out.bias = sol.x.segment<3>(6);
  out.sigma = std::sqrt(sol.sigma2);
  out.std.scale = sol.serial_std.segment<3>(0);
  out.std.rotation = sol.serial_std.segment<3>(3);
  out.std.bias = sol.short_std.segment<3>(6);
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

// Multi-position accelerometer calibration of the whole array at once
// (Panahandeh/Skog multi-position ML, Nilsson/Skog/Handel force alignment):
//   a_jp = diag(k_j) (I - [theta_j x]) R_j g u_p + b_j + v,
// R_j the IMU's coarse mounting (fixed), u_p the unknown unit gravity-opposite direction of position p in the array
// frame (2 nuisance parameters each). theta_ref is fixed to 0 unless face
// normals tie u_p to the fixture: then residuals (u_p - n_p) / normal_std.
#include <Eigen/Geometry>

#include "detail.hpp"
#include "imanav/nav/attitude.hpp"

namespace imanav::calibration::detail {
namespace {

using Eigen::Vector3d;

// Orthonormal basis of the plane orthogonal to u.
Eigen::Matrix<double, 3, 2> tangent(const Vector3d& u) {
  const Vector3d a = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> t;
  t.col(0) = u.cross(a).normalized();
  t.col(1) = u.cross(t.col(0));
  return t;
}

struct Layout {
  int imus = 0, reference = 0, positions = 0;
  bool free_reference = false;
  std::vector<int> imu_offset;  // k(3) [theta(3)] b(3)
  int up_offset = 0;
  int drift_offset = -1;  // d(3) per IMU when the drift is modelled
  int size = 0;
  Layout(int j, int ref, int p, bool free_ref, bool drift)
      : imus(j), reference(ref), positions(p), free_reference(free_ref) {
    for (int i = 0; i < j; ++i) {
      imu_offset.push_back(size);
      size += (i == ref && !free_ref) ? 6 : 9;
    }
    up_offset = size;
    size += 2 * p;
    if (drift) {
      drift_offset = size;
      size += 3 * j;
    }
  }
  Vector3d drift(const Eigen::VectorXd& x, int j) const {
    return drift_offset >= 0 ? Vector3d(x.segment<3>(drift_offset + 3 * j)) : Vector3d::Zero();
  }
  bool hasTheta(int j) const { return j != reference || free_reference; }
  Vector3d k(const Eigen::VectorXd& x, int j) const { return x.segment<3>(imu_offset[j]); }
  Vector3d theta(const Eigen::VectorXd& x, int j) const {
    return hasTheta(j) ? Vector3d(x.segment<3>(imu_offset[j] + 3)) : Vector3d::Zero();
  }
  int biasIndex(int j) const { return imu_offset[j] + (hasTheta(j) ? 6 : 3); }
  Vector3d bias(const Eigen::VectorXd& x, int j) const { return x.segment<3>(biasIndex(j)); }
};

}  // namespace

Eigen::Matrix3d triadModel(const Vector3d& k, const Vector3d& theta) {
  return k.asDiagonal() * (Eigen::Matrix3d::Identity() - nav::skew(theta));
}

AccelFit fitAccelerometers(const std::vector<const StaticStats*>& pos, int ref, double g, double normal_std,
                           const std::vector<Eigen::Matrix3d>& mounting, bool drift) {
  const int imus = static_cast<int>(pos.front()->accel.size());
  const int np = static_cast<int>(pos.size());
  int normals = 0;
  for (const StaticStats* p : pos) normals += p->has_normal ? 1 : 0;
  const Layout L(imus, ref, np, normals >= 3, drift);
  // Position times relative to their mean, in units of the session's span.
  std::vector<double> tau(np);
  double t_mean = 0.0;
  for (const StaticStats* p : pos) t_mean += p->time / np;
  const double span = std::max(pos.back()->time - pos.front()->time, 1.0);
  for (int p = 0; p < np; ++p) tau[p] = (pos[p]->time - t_mean) / span;

  // Per-IMU sigma of a position mean: median over positions of sigma / sqrt(n).
  std::vector<double> sigma(imus);
  for (int j = 0; j < imus; ++j) {
    std::vector<double> s;
    for (const StaticStats* p : pos) s.push_back(p->accel_sigma[j] / std::sqrt(static_cast<double>(p->samples[j])));
    sigma[j] = std::max(median(s), 1e-9);
  }
  std::vector<Vector3d> u0;
  std::vector<Eigen::Matrix<double, 3, 2>> tan;
  for (const StaticStats* p : pos) {
    u0.push_back(p->accel[ref].normalized());
    tan.push_back(tangent(u0.back()));
  }
  auto up = [&](const Eigen::VectorXd& x, int p) {
    return Vector3d(nav::quatFromRotationVector(tan[p] * x.segment<2>(L.up_offset + 2 * p)) * u0[p]);
  };
  const int m = 3 * imus * np + 3 * (L.free_reference ? normals : 0);
  const Residuals f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    int i = 0;
    for (int p = 0; p < np; ++p) {
      const Vector3d u = up(x, p);
      for (int j = 0; j < imus; ++j) {
        const Vector3d e = pos[p]->accel[j] - (triadModel(L.k(x, j), L.theta(x, j)) * mounting[j] * (g * u) + L.bias(x, j) +
                                               tau[p] * L.drift(x, j));
        r.segment<3>(i) = e / sigma[j];
        i += 3;
      }
      if (L.free_reference && pos[p]->has_normal) {
        r.segment<3>(i) = (u - pos[p]->normal) / normal_std;
        i += 3;
      }
    }
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(L.size);
  for (int j = 0; j < imus; ++j) x0.segment<3>(L.imu_offset[j]).setOnes();
  // Variance groups: each IMU's residuals, the face-normal residuals.
  ResidualLayout layout;
  layout.lags = serialLags(np);
  for (int p = 0; p < np; ++p) {
    for (int j = 0; j < imus; ++j) {
      layout.epoch.insert(layout.epoch.end(), 3, p);
      layout.group.insert(layout.group.end(), 3, j);
    }
    if (L.free_reference && pos[p]->has_normal) {
      layout.epoch.insert(layout.epoch.end(), 3, -1);
      layout.group.insert(layout.group.end(), 3, imus);
    }
  }
  const LsqResult sol = solveLsq(m, f, x0, &layout);
  if (!sol.x.allFinite()) throw CalibrationError("accelerometer fit diverged (non-finite parameters)");

  AccelFit out;
  out.sigma = std::sqrt(sol.sigma2);
  for (int j = 0; j < imus; ++j) {
    out.k.push_back(L.k(sol.x, j));
    out.theta.push_back(L.theta(sol.x, j));
    out.bias.push_back(L.bias(sol.x, j));
    TriadStd s;
    s.scale = sol.serial_std.segment<3>(L.imu_offset[j]);
    if (L.hasTheta(j)) s.rotation = sol.serial_std.segment<3>(L.imu_offset[j] + 3);
    s.bias = sol.short_std.segment<3>(L.biasIndex(j));
    out.std.push_back(s);
  }
  for (int p = 0; p < np; ++p) {
    const Vector3d u = up(sol.x, p);
    out.up.push_back(u);
    double e2 = 0.0, n2 = 0.0;
    for (int j = 0; j < imus; ++j) {
      const Vector3d e = pos[p]->accel[j] - (triadModel(out.k[j], out.theta[j]) * mounting[j] * (g * u) + out.bias[j] +
                                             tau[p] * L.drift(sol.x, j));
      e2 += e.squaredNorm();
      n2 += e.squaredNorm() / (sigma[j] * sigma[j]);
    }
    out.rms.push_back(std::sqrt(e2 / (3.0 * imus)));
    out.normalized.push_back(std::sqrt(n2 / (3.0 * imus)));
  }
  return out;
}

}  // namespace imanav::calibration::detail

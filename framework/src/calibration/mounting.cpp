#include "imanav/calibration/mounting.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "imanav/nav/attitude.hpp"

namespace imanav::calibration {

Eigen::Matrix3d nearestAxisPermutation(const Eigen::Matrix3d& r) {
  std::array<int, 3> perm{0, 1, 2};
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double best_score = -1e300;
  do {
    Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
    double score = 0.0;
    for (int i = 0; i < 3; ++i) {
      p(i, perm[i]) = r(i, perm[i]) >= 0.0 ? 1.0 : -1.0;
      score += std::abs(r(i, perm[i]));
    }
    if (p.determinant() < 0.0) {  // flip the weakest axis: a rotation, not a reflection
      int weakest = 0;
      for (int i = 1; i < 3; ++i) {
        if (std::abs(r(i, perm[i])) < std::abs(r(weakest, perm[weakest]))) weakest = i;
      }
      p(weakest, perm[weakest]) = -p(weakest, perm[weakest]);
      score -= 2.0 * std::abs(r(weakest, perm[weakest]));
    }
    if (score > best_score) {
      best_score = score;
      best = p;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

Eigen::Vector3d mountingAngles(const Eigen::Matrix3d& r) {
  const nav::EulerAngles e = nav::eulerFromDcm(r.transpose());
  return Eigen::Vector3d(e.yaw, e.pitch, e.roll).unaryExpr([](double x) {
    return x <= -M_PI + 1e-12 ? x + 2.0 * M_PI : x + 0.0;  // + 0.0 turns -0 into 0
  });
}

Eigen::Matrix3d mountingFromAngles(const Eigen::Vector3d& ypr) {
  return nav::dcmFromEuler(nav::EulerAngles{ypr.x(), ypr.y(), ypr.z()}).transpose();
}

double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = 0.5 * ((a.transpose() * b).trace() - 1.0);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

MountingEstimate estimateMounting(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y) {
  const double n = static_cast<double>(x.size());
  const Eigen::Vector3d mx = std::accumulate(x.begin(), x.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / n;
  const Eigen::Vector3d my = std::accumulate(y.begin(), y.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / n;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t p = 0; p < x.size(); ++p) h += (x[p] - mx) * (y[p] - my).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  MountingEstimate m;
  m.fit = svd.matrixV() * d * svd.matrixU().transpose();
  m.nearest = nearestAxisPermutation(m.fit);
  m.distance = rotationAngle(m.fit, m.nearest);
  return m;
}

}  // namespace imanav::calibration

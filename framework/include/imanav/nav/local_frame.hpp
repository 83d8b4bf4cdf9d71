#pragma once
// A fixed local tangent plane: ENU metres around an origin (lat, lon, h),
// computed exactly through ECEF (no flat-earth approximation).
#include <Eigen/Core>

namespace imanav::nav {

class LocalFrame {
 public:
  explicit LocalFrame(const Eigen::Vector3d& origin_llh);

  const Eigen::Vector3d& origin() const { return origin_llh_; }

  // llh [rad, rad, m] -> ENU [m] in the tangent plane at the origin.
  Eigen::Vector3d toEnu(const Eigen::Vector3d& llh) const;

  // ENU [m] -> llh.
  Eigen::Vector3d toLlh(const Eigen::Vector3d& enu) const;

  // ENU-frame vector at the origin -> ECEF-frame vector and back (rotation only).
  const Eigen::Matrix3d& rotationEcefToEnu() const { return c_en_; }

 private:
  Eigen::Vector3d origin_llh_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d c_en_;  // C_e^n at the origin
};

}  // namespace imanav::nav

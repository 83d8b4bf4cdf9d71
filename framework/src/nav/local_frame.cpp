#include "imanav/nav/local_frame.hpp"

#include "imanav/nav/geodetic.hpp"

namespace imanav::nav {

LocalFrame::LocalFrame(const Eigen::Vector3d& origin_llh)
    : origin_llh_(origin_llh),
      origin_ecef_(llhToEcef(origin_llh)),
      c_en_(nav::rotationEcefToEnu(origin_llh.x(), origin_llh.y())) {}

Eigen::Vector3d LocalFrame::toEnu(const Eigen::Vector3d& llh) const {
  return c_en_ * (llhToEcef(llh) - origin_ecef_);
}

Eigen::Vector3d LocalFrame::toLlh(const Eigen::Vector3d& enu) const {
  return ecefToLlh(origin_ecef_ + c_en_.transpose() * enu);
}

}  // namespace imanav::nav

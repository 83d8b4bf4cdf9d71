#include "imanav/fusion/joint_filter.hpp"

namespace imanav::fusion {

JointFilter::JointFilter(const GnssInsConfig& config, std::unique_ptr<filters::Filter> filter)
    : core_(config, std::move(filter)) {}

nav::NavState JointFilter::output(const nav::NavState& y_tilde, const nav::NavState& y_ima_hat) const {
  const Vector9d x = core_.error();
  nav::NavState y = correctNav6(y_tilde, translational(x));  // eq. (27)
  nav::NavState att = y_ima_hat;                             // eq. (28)
  if (core_.dim() >= 9) att = correctNav(y_ima_hat, Vector9d((Vector9d() << x.head<3>(), Vector6d::Zero()).finished()));
  y.q_nb = att.q_nb;
  return y;
}

}  // namespace imanav::fusion

#pragma once
// Layer 3, the GPS-IMA joint optimization layer (sec. II.D), eqs. (24)-(28):
// a GnssInsFilter about the layer-2 output Y*_IMA,
//   Z' = Y*_IMA - Y_GPS with H' = diag(1,1,1,R_M,R_N cos L,1)   (eq. 26),
//   Y* = Y~ - X' hat                                          (eq. 27),
//   attitude of Y* from Y_IMA hat                             (eq. 28),
// 6 states (eq. 24, the paper) or 9 (attitude estimated too: the closed-loop
// interpretation, docs/paper-mapping.md).
#include <memory>

#include "imanav/fusion/gnss_ins_filter.hpp"

namespace imanav::fusion {

class JointFilter {
 public:
  JointFilter(const GnssInsConfig& config, std::unique_ptr<filters::Filter> filter);

  filters::FilterStatus reset(const Eigen::Vector3d& llh) { return core_.reset(llh); }
  filters::FilterStatus reset(const Eigen::Vector3d& llh, const InitialUncertainty& sigma) {
    return core_.reset(llh, sigma);
  }
  // eq. (25) (or eq. 3 with 9 states) about the layer-2 output.
  filters::FilterStatus predict(const nav::NavState& start, const nav::NavState& end,
                                const nav::ImuMeasurement& mean_sample, double dt) {
    return core_.predict(start, end, mean_sample, dt);
  }
  // eq. (26); w_ib_b: the mean sample's angular rate (lever arm).
  GnssDecision update(const nav::NavState& y_star_ima, const nav::GnssMeasurement& gps,
                      const Eigen::Vector3d& w_ib_b = Eigen::Vector3d::Zero()) {
    return core_.update(y_star_ima, gps, w_ib_b);
  }
  // eqs. (27)-(28): velocity/position of y_tilde minus X' hat, attitude of
  // y_ima_hat (corrected by phi hat when the attitude is estimated).
  nav::NavState output(const nav::NavState& y_tilde, const nav::NavState& y_ima_hat) const;

  Vector9d error() const { return core_.error(); }
  filters::FilterStatus clearError() { return core_.clearError(); }
  const GnssInsFilter& core() const { return core_; }

 private:
  GnssInsFilter core_;
};

}  // namespace imanav::fusion

#include "imanav/fusion/error_process_model.hpp"

#include <limits>
#include <stdexcept>

namespace imanav::fusion {

ErrorProcessModel::ErrorProcessModel(int dim, const nav::SensorStateModel& sensors) : dim_(dim), sensors_(sensors) {
  if (dim != 9 && dim != 6 && dim != 15 && dim != 21)
    throw std::invalid_argument("ErrorProcessModel: dim must be 6, 9, 15 or 21");
}

void ErrorProcessModel::setContext(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end) {
  start_ = start;
  end_ = end;
}

void ErrorProcessModel::propagate(const filters::StateVector& x, double dt, filters::StateVector& out) const {
  out.resize(dim_);
  if (dim_ > 9) {
    nav::sensorErrorPropagateHeunPoints(x.data(), dim_, 1, start_, end_, sensors_, dt, out.data());  // eq. (6)
  } else if (dim_ == 9) {
    out = nav::errorPropagateHeun(x.head<9>(), start_, end_, dt);  // eq. (6)
  } else {
    out = nav::errorPropagateHeun6(x.head<6>(), start_, end_, dt);  // eq. (25)
  }
}

void ErrorProcessModel::propagatePoints(const filters::SigmaMatrix& X, double dt, filters::SigmaMatrix& Y) const {
  if (X.rows() != dim_) {  // a state of the wrong size: no value
    Y.setConstant(dim_, X.cols(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  Y.resize(dim_, X.cols());
  if (dim_ > 9) {
    nav::sensorErrorPropagateHeunPoints(X.data(), dim_, X.cols(), start_, end_, sensors_, dt, Y.data());  // eq. (6)
  } else if (dim_ == 9) {
    nav::errorPropagateHeunPoints(X.data(), X.cols(), start_, end_, dt, Y.data());  // eq. (6)
  } else {
    nav::errorPropagateHeun6Points(X.data(), X.cols(), start_, end_, dt, Y.data());  // eq. (25)
  }
}

bool ErrorProcessModel::jacobian(const filters::StateVector& x, double dt, filters::StateMatrix& F) const {
  F.resize(dim_, dim_);
  if (dim_ > 9) {
    F = nav::sensorErrorTransition(x, start_, end_, sensors_, dt);
  } else if (dim_ == 9) {
    F = nav::errorTransition(x.head<9>(), start_, end_, dt);
  } else {
    F = nav::errorTransition6(x.head<6>(), start_, end_, dt);
  }
  return true;
}

filters::StateMatrix ErrorProcessModel::continuousJacobian() const {
  filters::StateMatrix F(dim_, dim_);
  if (dim_ > 9) {
    F = nav::sensorErrorJacobian(nav::ErrorStateVector::Zero(dim_), start_, sensors_);
  } else if (dim_ == 9) {
    F = nav::errorJacobian(nav::Vector9d::Zero(), start_);
  } else {
    F = nav::errorJacobian6(nav::Vector6d::Zero(), start_);
  }
  return F;
}

nav::ErrorModelContext errorContext(const nav::NavState& nominal, const nav::ImuMeasurement& sample) {
  nav::ErrorModelContext c;
  c.llh = nominal.llh;
  c.vel_enu = nominal.vel_enu;
  c.c_bn = nominal.q_nb.toRotationMatrix();
  c.f_b = sample.accel;
  c.w_ib_b = sample.gyro;
  nav::prepareErrorContext(c);
  return c;
}

}  // namespace imanav::fusion

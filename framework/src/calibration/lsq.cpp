#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "detail.hpp"

namespace imanav::calibration::detail {
namespace {

struct Functor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  int n = 0, m = 0;
  const Residuals* f = nullptr;
  int inputs() const { return n; }
  int values() const { return m; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    (*f)(x, r);
    return 0;
  }
};

}  // namespace

LsqResult solveLsq(int m, const Residuals& f, const Eigen::VectorXd& x0) {
  Functor fun;
  fun.n = static_cast<int>(x0.size());
  fun.m = m;
  fun.f = &f;
  Eigen::NumericalDiff<Functor, Eigen::Central> diff(fun);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Functor, Eigen::Central>> lm(diff);
  lm.parameters.xtol = 1e-14;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 400 * (fun.n + 1);
  LsqResult out;
  out.x = x0;
  const auto status = lm.minimize(out.x);
  out.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::FtolTooSmall;
  Eigen::VectorXd r(m);
  f(out.x, r);
  Eigen::MatrixXd jac(m, fun.n);
  diff.df(out.x, jac);
  out.sigma2 = r.squaredNorm() / std::max(1, m - fun.n);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(sv.size());
  for (int i = 0; i < sv.size(); ++i) {
    if (sv(i) > 1e-12 * sv(0)) inv(i) = 1.0 / (sv(i) * sv(i));
  }
  out.covariance = out.sigma2 * svd.matrixV() * inv.asDiagonal() * svd.matrixV().transpose();
  out.converged = out.converged && r.allFinite();
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace imanav::calibration::detail

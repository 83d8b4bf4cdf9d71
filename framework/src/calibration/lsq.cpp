#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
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

LsqResult solveLsq(int m, const Residuals& f, const Eigen::VectorXd& x0, const std::vector<int>& epoch, int lags) {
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
  const Eigen::MatrixXd h_inv = svd.matrixV() * inv.asDiagonal() * svd.matrixV().transpose();
  out.std = (out.sigma2 * h_inv.diagonal()).cwiseMax(0.0).cwiseSqrt();
  if (!epoch.empty()) {
    const int positions = *std::max_element(epoch.begin(), epoch.end()) + 1;
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(fun.n, std::max(positions, 0));
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(fun.n, fun.n);
    for (int i = 0; i < m; ++i) {
      const Eigen::VectorXd gi = jac.row(i).transpose() * r(i);
      if (epoch[i] >= 0) {
        g.col(epoch[i]) += gi;
      } else {
        s += gi * gi.transpose();
      }
    }
    for (int l = 0; l <= lags; ++l) {
      const double w = 1.0 - static_cast<double>(l) / (lags + 1.0);
      for (int p = l; p < positions; ++p) {
        const Eigen::MatrixXd c = g.col(p) * g.col(p - l).transpose();
        s += l == 0 ? c : Eigen::MatrixXd(w * (c + c.transpose()));
      }
    }
    const double dof = static_cast<double>(m) / std::max(1, m - fun.n);
    const Eigen::VectorXd hac = (dof * (h_inv * s * h_inv).diagonal()).cwiseMax(0.0).cwiseSqrt();
    out.serial_std = out.std.cwiseMax(hac);
    // Successive differences of each residual series across positions.
    std::vector<int> index(m, -1), last(positions + 1, 0);
    std::vector<std::vector<double>> series;
    for (int i = 0; i < m; ++i) {
      if (epoch[i] < 0) continue;
      const int k = last[epoch[i]]++;
      if (k >= static_cast<int>(series.size())) series.resize(k + 1, std::vector<double>(positions, NAN));
      series[k][epoch[i]] = r(i);
    }
    double d2 = 0.0;
    int pairs = 0;
    for (const auto& v : series) {
      for (int p = 1; p < positions; ++p) {
        if (std::isfinite(v[p]) && std::isfinite(v[p - 1])) {
          d2 += (v[p] - v[p - 1]) * (v[p] - v[p - 1]);
          ++pairs;
        }
      }
    }
    const double short2 = pairs > 0 ? d2 / (2.0 * pairs) * dof : out.sigma2;
    out.short_std = (short2 * h_inv.diagonal()).cwiseMax(0.0).cwiseSqrt();
  } else {
    out.serial_std = out.std;
    out.short_std = out.std;
  }
  out.converged = out.converged && r.allFinite();
  return out;
}

int serialLags(int positions) { return std::max(1, positions / 4); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace imanav::calibration::detail

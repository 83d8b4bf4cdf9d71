#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <map>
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

namespace {

// H^-1 (sum_g c_g J_g^T J_g) H^-1: the covariance with one variance c_g per residual group.
Eigen::VectorXd groupStd(const Eigen::MatrixXd& jac, const Eigen::MatrixXd& h_inv, const std::vector<int>& group,
                         const std::vector<double>& c) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(jac.cols(), jac.cols());
  for (std::size_t g = 0; g < c.size(); ++g) {
    Eigen::MatrixXd jg(0, jac.cols());
    std::vector<int> rows;
    for (int i = 0; i < static_cast<int>(group.size()); ++i) {
      if (group[i] == static_cast<int>(g)) rows.push_back(i);
    }
    jg.resize(static_cast<int>(rows.size()), jac.cols());
    for (std::size_t k = 0; k < rows.size(); ++k) jg.row(static_cast<int>(k)) = jac.row(rows[k]);
    s += c[g] * jg.transpose() * jg;
  }
  return (h_inv * s * h_inv).diagonal().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

LsqResult solveLsq(int m, const Residuals& f, const Eigen::VectorXd& x0, const ResidualLayout* layout) {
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
  out.serial_std = out.short_std = out.std;
  out.converged = out.converged && r.allFinite();
  if (layout == nullptr) return out;

  const std::vector<int>& epoch = layout->epoch;
  const std::vector<int>& group = layout->group;
  const int groups = *std::max_element(group.begin(), group.end()) + 1;
  const int positions = *std::max_element(epoch.begin(), epoch.end()) + 1;
  // Per group: residual sum of squares, redundancy (sum of 1 - leverage),
  // successive differences of each series (same group, same place in its
  // position's block) across positions.
  std::vector<double> rss(groups, 0.0), redundancy(groups, 0.0), d2(groups, 0.0);
  std::vector<int> pairs(groups, 0);
  const Eigen::MatrixXd jh = jac * h_inv;
  std::vector<int> used(static_cast<std::size_t>(std::max(positions, 0)) + 1, 0);
  std::map<std::pair<int, int>, std::map<int, double>> series;  // (group, place) -> epoch -> r
  for (int i = 0; i < m; ++i) {
    rss[group[i]] += r(i) * r(i);
    redundancy[group[i]] += 1.0 - jh.row(i).dot(jac.row(i));
    if (epoch[i] >= 0) series[{group[i], used[epoch[i]]++}][epoch[i]] = r(i);
  }
  for (const auto& [key, v] : series) {
    for (auto it = std::next(v.begin()); it != v.end(); ++it) {
      const auto prev = std::prev(it);
      if (it->first != prev->first + 1) continue;
      d2[key.first] += (it->second - prev->second) * (it->second - prev->second);
      ++pairs[key.first];
    }
  }
  std::vector<double> level(groups), step(groups);
  for (int g = 0; g < groups; ++g) {
    const double n_g = static_cast<double>(std::count(group.begin(), group.end(), g));
    const double dof = n_g / std::max(redundancy[g], 1.0);
    level[g] = rss[g] / std::max(redundancy[g], 1.0);
    step[g] = pairs[g] > 0 ? d2[g] / (2.0 * pairs[g]) * dof : level[g];
  }
  out.std = groupStd(jac, h_inv, group, level);
  out.short_std = groupStd(jac, h_inv, group, step);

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
  for (int l = 0; l <= layout->lags; ++l) {
    const double w = 1.0 - static_cast<double>(l) / (layout->lags + 1.0);
    for (int p = l; p < positions; ++p) {
      const Eigen::MatrixXd c = g.col(p) * g.col(p - l).transpose();
      s += l == 0 ? c : Eigen::MatrixXd(w * (c + c.transpose()));
    }
  }
  const double dof = static_cast<double>(m) / std::max(1, m - fun.n);
  out.serial_std = out.std.cwiseMax((dof * (h_inv * s * h_inv).diagonal()).cwiseMax(0.0).cwiseSqrt());
  return out;
}

int serialLags(int positions) { return std::max(1, positions / 4); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace imanav::calibration::detail

#include "imanav/filters/random.hpp"

#include <cmath>

namespace imanav::filters {

double GaussianRng::uniform() {
  return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
}

double GaussianRng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

StateVector GaussianRng::sample(const StateMatrix& L) {
  StateVector w(L.rows());
  for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = normal();
  return L.triangularView<Eigen::Lower>() * w;
}

MeasVector GaussianRng::sample(const MeasMatrix& L) {
  MeasVector w(L.rows());
  for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = normal();
  return L.triangularView<Eigen::Lower>() * w;
}

}  // namespace imanav::filters

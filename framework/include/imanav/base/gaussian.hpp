#pragma once
// Seeded standard-normal generator: std::mt19937_64 + Box-Muller written out
// by hand, so a seed gives the same sequence with any standard library
// (std::normal_distribution is implementation-defined). Allocation-free.
// The one Gaussian generator of imanav: the simulators' noise streams and the
// filter conformance scenarios.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <Eigen/Core>

namespace imanav {

class GaussianRng {
 public:
  explicit GaussianRng(std::uint64_t seed = 0) : engine_(seed) {}

  void seed(std::uint64_t s) {
    engine_.seed(s);
    has_spare_ = false;
  }

  // Uniform in (0, 1]: 53 random bits.
  double uniform() { return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53; }

  // Standard normal N(0, 1).
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double a = 2.0 * std::numbers::pi * uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

  // A sample of N(0, L L^T) given the lower Cholesky factor L (any square
  // Eigen matrix); the vector has L's column type.
  template <class Factor>
  typename Factor::ColXpr::PlainObject sample(const Factor& L) {
    typename Factor::ColXpr::PlainObject w(L.rows());
    for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = (*this)();
    typename Factor::ColXpr::PlainObject x = L.template triangularView<Eigen::Lower>() * w;
    return x;
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace imanav

#pragma once
// Seeded Gaussian samples that are bit-identical on every platform and
// standard library (std::normal_distribution is implementation-defined):
// std::mt19937_64 with the Marsaglia polar method.
#include <cstdint>
#include <random>

#include "imanav/filters/types.hpp"

namespace imanav::filters {

class GaussianRng {
 public:
  explicit GaussianRng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in (0, 1) from the top 53 bits.
  double uniform();
  // Standard normal.
  double normal();
  // Sample of N(0, L L^T) given the lower Cholesky factor L.
  StateVector sample(const StateMatrix& L);
  MeasVector sample(const MeasMatrix& L);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace imanav::filters

#include "imanav/filters/filter.hpp"

#include <Eigen/Cholesky>

namespace imanav::filters {

double Filter::lastNis() const {
  const MeasVector& nu = lastInnovation();
  if (nu.size() == 0) return 0.0;
  const Eigen::LLT<MeasMatrix> llt(lastInnovationCovariance());
  return nu.dot(llt.solve(nu));
}

}  // namespace imanav::filters

// ErrorProcessModel::propagatePoints (all sigma points in one call) against
// propagate() point by point: the same bits, for the 9- and 6-state models.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>

#include "imanav/fusion/error_process_model.hpp"
#include "imanav/nav/attitude.hpp"

using namespace imanav;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

nav::ErrorModelContext context(double lat_deg, double speed) {
  nav::NavState s;
  s.llh = Eigen::Vector3d(lat_deg * kDeg, 108.9 * kDeg, 500.0);
  s.vel_enu = Eigen::Vector3d(speed, 0.3 * speed, -1.0);
  s.q_nb = nav::quatFromEuler({40 * kDeg, 3 * kDeg, -2 * kDeg});
  nav::ImuMeasurement m;
  m.accel = Eigen::Vector3d(0.2, 0.5, 9.81);
  m.gyro = Eigen::Vector3d(1e-3, -2e-3, 4e-3);
  return fusion::errorContext(s, m);
}

}  // namespace

TEST_CASE("propagatePoints equals propagate point by point", "[error_process_model]") {
  for (const int dim : {9, 6}) {
    fusion::ErrorProcessModel model(dim);
    model.setContext(context(34.2, 60.0), context(34.20001, 60.4));
    for (const int count : {1, 4, 2 * dim + 1}) {
      CAPTURE(dim, count);
      filters::SigmaMatrix X(dim, count);
      for (int k = 0; k < count; ++k)
        for (int i = 0; i < dim; ++i) X(i, k) = std::sin(1.0 + 7.0 * k + i) * (i >= dim - 3 ? 1e-6 : 0.1);
      filters::SigmaMatrix Y;
      model.propagatePoints(X, 0.01, Y);
      REQUIRE(Y.rows() == dim);
      REQUIRE(Y.cols() == count);
      for (int k = 0; k < count; ++k) {
        filters::StateVector x = X.col(k), y;
        model.propagate(x, 0.01, y);
        CHECK(std::memcmp(y.data(), Y.col(k).data(), sizeof(double) * dim) == 0);
      }
    }
  }
}

TEST_CASE("propagatePoints of states of the wrong size gives NaN", "[error_process_model]") {
  fusion::ErrorProcessModel model(9);
  model.setContext(context(34.2, 60.0), context(34.2, 60.0));
  const filters::SigmaMatrix X = filters::SigmaMatrix::Zero(6, 13);
  filters::SigmaMatrix Y;
  model.propagatePoints(X, 0.01, Y);
  CHECK(Y.rows() == 9);
  CHECK(Y.cols() == 13);
  CHECK(Y.array().isNaN().all());
}

// No heap allocation per predict/update, for every filter at the largest sizes.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "test_filter_list.hpp"
#include "test_models.hpp"

using namespace imanav::filters;
using filters_test::SmoothMeasurement;
using filters_test::SmoothProcess;

TEST_CASE("allocation counter sees operator new and Eigen heap storage", "[alloc]") {
  alloc_counter::start();
  std::vector<int> v(100);
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(20, 20);
  const long n = alloc_counter::stop();
  CHECK(v.size() + m.size() > 0);
  CHECK(n >= 2);
}

TEST_CASE("predict and update do not allocate after warm-up", "[alloc]") {
  struct Dims { int n, m; };
  for (const Dims d : {Dims{9, 9}, Dims{15, 6}}) {
    for (bool analytic : {true, false}) {
      const SmoothProcess process(d.n, analytic);
      const SmoothMeasurement meas(d.m, d.n, analytic);
      const StateMatrix Q = 1e-3 * StateMatrix::Identity(d.n, d.n);
      const MeasMatrix R = 1e-2 * MeasMatrix::Identity(d.m, d.m);
      const StateVector x0 = StateVector::LinSpaced(d.n, 0.1, 1.0);
      const StateMatrix P0 = 0.5 * StateMatrix::Identity(d.n, d.n);
      MeasVector z = MeasVector::LinSpaced(d.m, 0.2, 1.2);
      for (const auto& nf : filters_test::allFilters()) {
        INFO(nf.name << " n=" << d.n << " m=" << d.m << " analytic=" << analytic);
        auto f = nf.make();
        REQUIRE(f->reset(x0, P0).ok());
        REQUIRE(f->predict(process, Q, 0.1).ok());
        REQUIRE(f->update(meas, z, R).ok());

        int failures = 0;
        double sink = 0.0;
        alloc_counter::start();
        for (int k = 0; k < 20; ++k) {
          failures += !f->predict(process, Q, 0.1).ok();
          z(0) += 0.01;
          failures += !f->update(meas, z, R).ok();
          sink += f->state()(0) + f->covariance()(0, 0) + f->lastInnovation()(0) +
                  f->lastInnovationCovariance()(0, 0);
        }
        failures += f->predict(process, Q, -1.0).ok();  // error path
        failures += !f->setState(f->state()).ok();
        failures += !f->reset(x0, P0).ok();
        const long allocations = alloc_counter::stop();
        CHECK(failures == 0);
        CHECK(std::isfinite(sink));
        CHECK(allocations == 0);
      }
    }
  }
}

TEST_CASE("allocation counter sees allocations made inside the library", "[alloc]") {
  UkfParams bad;
  bad.alpha = -1.0;
  alloc_counter::start();
  bool threw = false;
  try {
    Ukf ukf(bad);
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  const long n = alloc_counter::stop();
  CHECK(threw);
  CHECK(n >= 1);
}

#include <catch2/catch.hpp>

#include <cmath>

#include "imanav/nav/earth.hpp"
#include "imanav/nav/nav_error.hpp"
#include "imanav/runtime/run_summary.hpp"
#include "runtime_fixtures.hpp"

using namespace imanav;

TEST_CASE("navigation errors: eq. (29) magnitudes in ENU metres", "[metrics]") {
  nav::NavState truth;
  truth.llh = {0.5, 2.0, 100.0};
  truth.vel_enu = {10, 0, 0};
  nav::NavState est = truth;
  const double lat = 0.5;
  est.llh.x() += 3.0 / (nav::meridianRadius(lat) + 100.0);                       // 3 m north
  est.llh.y() += 4.0 / ((nav::normalRadius(lat) + 100.0) * std::cos(lat));       // 4 m east
  est.llh.z() += 12.0;                                                           // 12 m up
  est.vel_enu += Eigen::Vector3d(0, 1, 0);
  est.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ())) * truth.q_nb;
  const nav::NavError e = nav::navError(est, truth);
  CHECK(e.position.x() == Approx(4.0).epsilon(1e-9));
  CHECK(e.position.y() == Approx(3.0).epsilon(1e-9));
  CHECK(e.position.z() == Approx(12.0));
  CHECK(e.velocity.norm() == Approx(1.0));
  CHECK(e.attitude.norm() == Approx(0.01).epsilon(1e-9));

  nav::NavErrorStats s;
  s.add(e, true);
  nav::NavError zero;
  s.add(zero, false);
  CHECK(s.position.rmse().value() == Approx(std::sqrt(13.0 * 13.0 / 2)));
  CHECK(s.horizontal.rmse().value() == Approx(std::sqrt(25.0 / 2)));
  CHECK(s.horizontal.max == Approx(5.0));
  CHECK(s.horizontal.last == 0.0);
  CHECK(s.attitude.count == 1);
}

TEST_CASE("run summaries round-trip and aggregate with standard deviations", "[metrics]") {
  RunSummary a, b;
  a.pipelines["three_layer"].values = {{"velocity_rmse", 1.0}, {"position_rmse", 10.0}};
  b.pipelines["three_layer"].values = {{"velocity_rmse", 3.0}, {"position_rmse", 14.0}};
  b.pipelines["gps_only"].values = {{"velocity_rmse", 5.0}};
  const auto dir = test::freshDir("summary");
  test::writeFile(dir / "s.json", runSummaryJson(a));
  const RunSummary back = readRunSummary((dir / "s.json").string());
  CHECK(back.pipelines.at("three_layer").values.at("velocity_rmse") == 1.0);
  const RunSummary agg = aggregateRuns({a, b});
  CHECK(agg.pipelines.at("three_layer").values.at("velocity_rmse") == 2.0);
  CHECK(agg.pipelines.at("three_layer").values.at("velocity_rmse_std") == Approx(std::sqrt(2.0)));
  CHECK(agg.pipelines.at("gps_only").values.at("velocity_rmse_std") == 0.0);
  const std::string table = formatTable2(agg);
  CHECK_THAT(table, Catch::Contains("velocity [m/s]") && Catch::Contains("1.2754") && Catch::Contains("50.1183"));
  test::writeFile(dir / "bad.json", "{\"runs\": []}");
  CHECK_THROWS_WITH(readRunSummary((dir / "bad.json").string()), Catch::Contains("bad.json") && Catch::Contains("pipelines"));
}

// gnss_outage: the fixes inside YAML windows (a list and a periodic series)
// dropped, every other one passed unchanged; the metrics node scores the same
// windows from the same parameters.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "imanav/runtime/run_summary.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

TEST_CASE("gnss_outage drops the fixes in its windows and passes the others unchanged", "[gnss_outage]") {
  const auto dir = freshDir("gnss_outage");
  const std::string windows = "windows: [5, 8.5], window_start: 20, window_length: 4, window_period: 10, window_count: 3";
  runGraph(dir,
           "graph: outage\nnodes:\n"
           "  sim: {plugin: sim_ima, params: {imu_count: 1, duration: 60, seed: 2, gnss_rate_hz: 2}}\n"
           "  cut: {plugin: gnss_outage, params: {" + windows + "}}\n"
           "  all: {plugin: dataset_writer, params: {dir: all}}\n"
           "  kept: {plugin: dataset_writer, params: {dir: kept}}\n"
           "connections:\n  - sim.gnss -> all.gnss\n  - sim.gnss -> cut.gnss\n  - cut.gnss -> kept.gnss\n"
           "  - sim.imu[0] -> all.imu\n  - sim.imu[0] -> kept.imu\n",
           dir / "out");
  const auto all = readCsv(dir / "out" / "all" / "gnss.csv");
  const auto kept = readCsv(dir / "out" / "kept" / "gnss.csv");
  auto inside = [](double t) {
    return (t >= 5 && t < 8.5) || (t >= 20 && t < 24) || (t >= 30 && t < 34) || (t >= 40 && t < 44);
  };
  std::size_t expected = 0;
  for (const auto& row : all) expected += inside(row[0]) ? 0 : 1;
  REQUIRE(all.size() > 100);
  CHECK(kept.size() == expected);
  CHECK(all.size() - kept.size() == 7 + 3 * 8);  // 2 Hz: [5, 8.5) holds 7 fixes, each 4 s window 8
  std::size_t j = 0;
  for (const auto& row : all) {
    if (inside(row[0])) continue;
    REQUIRE(j < kept.size());
    CHECK(kept[j++] == row);
  }
}

TEST_CASE("gnss_outage: malformed windows are refused at the parameter", "[gnss_outage]") {
  const auto dir = freshDir("gnss_outage_bad");
  auto build = [&](const std::string& params) {
    const std::string file = writeFile(dir / "graph.yaml",
                                       "graph: bad\nnodes:\n  sim: {plugin: sim_ima, params: {imu_count: 1, duration: 5}}\n"
                                       "  cut: {plugin: gnss_outage, params: {" + params + "}}\n"
                                       "connections:\n  - sim.gnss -> cut.gnss\n");
    return Graph::build(loadGraphSpec(file), builtinPlugins(), BuildOptions{(dir / "out").string(), "warn"});
  };
  CHECK_THROWS_WITH(build("windows: [1, 2, 3]"), Catch::Contains("windows needs start, end pairs, got 3 numbers"));
  CHECK_THROWS_WITH(build("windows: [4, 2]"), Catch::Contains("window 0 does not end after it starts"));
  CHECK_THROWS_WITH(build("window_count: 2, window_length: 5, window_period: 3"),
                    Catch::Contains("window_period must be at least window_length"));
  CHECK_THROWS_WITH(build("window_count: 1"), Catch::Contains("window_length must be positive"));
}

// sim_ima, strapdown and nav_writer allocate nothing per epoch in steady
// state: the calls of operator new (the plugins resolve to the replaced one
// too) are counted by the tests' allocation counter (tests/alloc_counter.hpp).
#include <catch2/catch.hpp>

#include <vector>

#include "alloc_counter.hpp"
#include "imanav/runtime/logging.hpp"
#include "imanav/runtime/plugin.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

// A node of a built-in plugin configured by hand; emissions are counted and
// the last one kept.
struct Driven : Output {
  Driven(const std::string& plugin, const std::string& params, const std::string& output_dir = "") {
    const PluginDescriptor* d = builtinPlugins().find(plugin);
    REQUIRE(d);
    node = d->create_node();
    IssueList issues;
    ctx.id = plugin;
    ctx.params = validateParams(d->params, ConfigNode::loadString(params, "test"), {}, plugin, issues);
    REQUIRE(issues.empty());
    ctx.log = logging::get(plugin + "-alloc", "off");
    ctx.ports = &d->ports;
    ctx.output_dir = output_dir;
    node->configure(ctx);
    node->start();
  }
  void emit(int, const Message& m, int) override {
    ++emitted;
    last = m;
    if (messageType(m) == MessageType::Imu) last_imu = m;
  }
  Timestamp now() const override { return 0; }

  std::unique_ptr<Node> node;
  NodeContext ctx;
  long emitted = 0;
  Message last;
  Message last_imu;
};

}  // namespace

TEST_CASE("allocations: sim_ima emits epochs and strapdown navigates without allocating", "[allocations]") {
  Driven sim("sim_ima", "{imu_count: 8, duration: 20, gnss_rate_hz: 10}");
  Driven sd("strapdown", "{calibration: \"builtin:calibration/paper-table1.yaml\", initial_llh_deg: [31.29, 121.5, 500]}");
  auto* source = sim.node->asSource();
  const int imu = sd.ctx.inputPort("imu");
  auto step = [&] {
    source->emitNext(sim);
    sd.node->process(Input{imu, 0, sim.last_imu}, sd);  // the epoch's truth_imu sample
  };
  for (int k = 0; k < 10; ++k) step();
  alloc_counter::start();
  for (int k = 0; k < 1000; ++k) step();
  const long allocations = alloc_counter::stopOperatorNew();
  CHECK(allocations == 0);
  alloc_counter::start();
  std::vector<double> probe(100);  // the counter works
  CHECK(alloc_counter::stopOperatorNew() >= 1);
  CHECK(probe.size() == 100);
  CHECK(sim.emitted == 1010 * (8 + 2) + 101);  // 8 IMUs + truth + truth_imu per epoch, GNSS at 10 Hz
  CHECK(sd.emitted == 1010);
  CHECK(std::get<NavSolution>(sd.last).llh.allFinite());
}

TEST_CASE("allocations: nav_writer writes csv, kfgins_nav and rtklib_pos without allocating", "[allocations][nav_writer]") {
  const auto dir = freshDir("navalloc");
  Driven sim("sim_ima", "{imu_count: 1, duration: 20}");
  Driven sd("strapdown", "{initial_llh_deg: [31.29, 121.5, 500]}");
  Driven csv("nav_writer", "{}", dir.string());
  Driven kf("nav_writer", "{format: kfgins_nav, gps_week: 2086, epoch_s: 259200}", dir.string());
  Driven pos("nav_writer", "{format: rtklib_pos}", dir.string());
  auto* source = sim.node->asSource();
  const int imu = sd.ctx.inputPort("imu");
  NavSolution with_covariance;
  auto step = [&] {
    source->emitNext(sim);
    sd.node->process(Input{imu, 0, sim.last_imu}, sd);
    csv.node->process(Input{0, 0, sd.last}, csv);
    kf.node->process(Input{0, 0, sd.last}, kf);
    // A solution with a covariance (RTKLIB sigmas from it), in a second CSV file too.
    with_covariance = std::get<NavSolution>(sd.last);
    with_covariance.producer = "cov";
    with_covariance.flags |= kNavHasCovariance;
    with_covariance.covariance.setIdentity();
    with_covariance.covariance *= 1e-12;
    const Message m(with_covariance);
    csv.node->process(Input{0, 0, m}, csv);
    pos.node->process(Input{0, 0, m}, pos);
  };
  for (int k = 0; k < 10; ++k) step();
  alloc_counter::start();
  for (int k = 0; k < 1000; ++k) step();
  const long allocations = alloc_counter::stopOperatorNew();
  CHECK(allocations == 0);
  for (Driven* w : {&csv, &kf, &pos}) w->node->finish();
  CHECK(lineCount(dir / "strapdown.csv") == 1 + 1010);
  CHECK(lineCount(dir / "cov.csv") == 1 + 1010);
  CHECK(lineCount(dir / "navresult.nav") == 1010);
  CHECK(lineCount(dir / "navresult.pos") == 5 + 1010);
}

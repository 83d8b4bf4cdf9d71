// Hot path: no engine allocates per IMU epoch or per GNSS fix after warm-up.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "engines.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

namespace {

template <typename AddImu, typename AddGnss>
long countAllocations(const Scenario& s, AddImu&& add_imu, AddGnss&& add_gnss) {
  std::size_t gi = 0;
  long count = -1;
  for (std::size_t k = 0; k < 700; ++k) {
    if (k == 300) alloc_counter::start();
    add_imu(k);
    while (gi < s.gnss.size() && s.gnss[gi].t <= (*s.truth)[k].nav.t) add_gnss(s.gnss[gi++]);
  }
  count = alloc_counter::stop();
  return count;
}

}  // namespace

TEST_CASE("fusion: engines do not allocate on the hot path", "[fusion][allocation]") {
  ScenarioOptions o;
  o.seconds = 120.0;
  const Scenario s = makeScenario(o);
  for (Interpretation mode : {Interpretation::kClosedLoop, Interpretation::kFaithful}) {
    INFO(toString(mode));
    ThreeLayerEngine e(mode == Interpretation::kClosedLoop ? closedLoopPreset(s.array_noise)
                                                           : faithfulPreset(s.array_noise));
    e.initialize(s.truth->front().nav);
    const long n = countAllocations(
        s,
        [&](std::size_t k) { e.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), kImus)); },
        [&](const nav::GnssMeasurement& f) { e.addGnss(f); });
    CHECK(n == 0);
  }
  for (SensorStates states : {SensorStates::kNone, SensorStates::kBiases, SensorStates::kBiasesAndScales}) {
    for (double interval : {0.0, 0.05}) {
    INFO("single IMU, " << toString(states) << ", covariance interval " << interval << " s");
    SingleImuConfig c = singleConfig(s.single_noise);
    c.filter.sensors.states = states;
    c.filter.propagation_interval = interval;
    c.filter.lever_arm = Eigen::Vector3d(0.2, 1.0, 0.8);
    SingleImuEngine single(c);
    single.initialize(s.truth->front().nav);
    CHECK(countAllocations(
              s, [&](std::size_t k) { single.addImu(s.single[k]); },
              [&](const nav::GnssMeasurement& f) { single.addGnss(f); }) == 0);
    }
  }
  {
    INFO("three-layer closed loop, 21 states in layer 3");
    ThreeLayerConfig c = closedLoopPreset(s.array_noise);
    c.joint.sensors.states = SensorStates::kBiasesAndScales;
    ThreeLayerEngine e(c);
    e.initialize(s.truth->front().nav);
    CHECK(countAllocations(
              s, [&](std::size_t k) { e.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), kImus)); },
              [&](const nav::GnssMeasurement& f) { e.addGnss(f); }) == 0);
  }
  VirtualImuConfig va;
  VirtualImuEngine virt(va, singleConfig(s.array_noise));
  virt.initialize(s.truth->front().nav);
  CHECK(countAllocations(
            s, [&](std::size_t k) { virt.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), kImus)); },
            [&](const nav::GnssMeasurement& f) { virt.addGnss(f); }) == 0);
  // The counter does count (guards against a silently disabled counter).
  alloc_counter::start();
  auto* p = new std::vector<double>(100);
  delete p;
  CHECK(alloc_counter::stop() > 0);
}

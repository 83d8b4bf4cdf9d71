#include "engines.hpp"

#include <catch2/catch.hpp>

#include "imanav/runtime/filter_factory.hpp"
#include "imanav/runtime/plugin_registry.hpp"

using namespace imanav;
using namespace imanav::fusion;

namespace fusion_test {
namespace {

template <typename AddGnss>
void feedGnss(const Scenario& s, std::size_t k, std::size_t& gi, AddGnss&& add) {
  const Timestamp t = (*s.truth)[k].nav.t;
  while (gi < s.gnss.size() && s.gnss[gi].t <= t) add(s.gnss[gi++]);
}

}  // namespace

FilterFactory filterFactory(const std::string& plugin) {
  static PluginRegistry registry;
  static const bool loaded = [] {
    std::vector<std::string> errors;
    registry.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
    return errors.empty();
  }();
  REQUIRE(loaded);
  return imanav::filterFactory(registry, plugin);
}

ThreeLayerConfig closedLoopPreset(const nav::ImuNoiseModel& noise, const std::string& filter) {
  ThreeLayerConfig c = closedLoopConfig(noise);
  c.local_filter = c.joint_filter = filterFactory(filter);
  return c;
}

ThreeLayerConfig faithfulPreset(const nav::ImuNoiseModel& noise, const std::string& filter) {
  ThreeLayerConfig c = faithfulConfig(noise);
  c.local_filter = c.joint_filter = filterFactory(filter);
  return c;
}

SingleImuConfig singleConfig(const nav::ImuNoiseModel& noise, const std::string& filter) {
  SingleImuConfig c;
  c.imu_noise = noise;
  c.filter_factory = filterFactory(filter);
  return c;
}

Errors runThreeLayer(const Scenario& s, ThreeLayerEngine& engine) {
  engine.initialize(s.truth->front().nav);
  std::size_t gi = 0;
  return evaluate(s, [&](std::size_t k) -> const nav::NavState& {
    engine.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), s.array[k].size()));
    feedGnss(s, k, gi, [&](const nav::GnssMeasurement& f) { engine.addGnss(f); });
    return engine.solution();
  });
}

Errors runThreeLayer(const Scenario& s, const ThreeLayerConfig& config) {
  ThreeLayerEngine engine(config);
  return runThreeLayer(s, engine);
}

Errors runSingle(const Scenario& s, const std::string& filter) {
  SingleImuEngine engine(singleConfig(s.single_noise, filter));
  engine.initialize(s.truth->front().nav);
  std::size_t gi = 0;
  return evaluate(s, [&](std::size_t k) -> const nav::NavState& {
    engine.addImu(s.single[k]);
    feedGnss(s, k, gi, [&](const nav::GnssMeasurement& f) { engine.addGnss(f); });
    return engine.solution();
  });
}

Errors runArrayImu(const Scenario& s, int i) {
  SingleImuEngine engine(singleConfig(s.array_noise));
  engine.initialize(s.truth->front().nav);
  std::size_t gi = 0;
  return evaluate(s, [&](std::size_t k) -> const nav::NavState& {
    engine.addImu(s.array[k][static_cast<std::size_t>(i)]);
    feedGnss(s, k, gi, [&](const nav::GnssMeasurement& f) { engine.addGnss(f); });
    return engine.solution();
  });
}

Errors runVirtual(const Scenario& s) {
  VirtualImuConfig array;
  array.imu_count = kImus;
  VirtualImuEngine engine(array, singleConfig(s.array_noise));
  engine.initialize(s.truth->front().nav);
  std::size_t gi = 0;
  return evaluate(s, [&](std::size_t k) -> const nav::NavState& {
    engine.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), s.array[k].size()));
    feedGnss(s, k, gi, [&](const nav::GnssMeasurement& f) { engine.addGnss(f); });
    return engine.solution();
  });
}

}  // namespace fusion_test

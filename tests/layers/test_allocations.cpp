// The fusion node plugins allocate nothing per epoch in steady state: the
// tests' allocation counter (alloc_counter.hpp: operator new and malloc,
// which the plugins resolve to too) counts every heap allocation.
#include <catch2/catch.hpp>

#include <array>

#include "alloc_counter.hpp"
#include "imanav/runtime/logging.hpp"
#include "imanav/runtime/plugin.hpp"
#include "imanav/runtime/plugin_registry.hpp"

using namespace imanav;

namespace {

PluginRegistry& plugins() {
  static PluginRegistry registry;
  static bool loaded = false;
  if (!loaded) {
    std::vector<std::string> errors;
    registry.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
    loaded = true;
  }
  return registry;
}

// A node of a built-in plugin configured by hand; the emissions of the last
// step are kept in fixed storage.
struct Driven : Output {
  Driven(const std::string& plugin, const std::string& params) {
    const PluginDescriptor* d = plugins().find(plugin);
    REQUIRE(d);
    node = d->create_node();
    IssueList issues;
    ctx.id = plugin;
    ctx.params = validateParams(d->params, ConfigNode::loadString(params, "test"), {}, plugin, issues);
    REQUIRE(issues.empty());
    ctx.log = logging::get(plugin + "-alloc", "off");
    ctx.ports = &d->ports;
    ctx.registry = &plugins();
    node->configure(ctx);
    node->start();
  }
  void emit(int port, const Message& m, int) override {
    if (count < static_cast<int>(out.size())) {
      ports[static_cast<std::size_t>(count)] = port;
      out[static_cast<std::size_t>(count++)] = m;
    }
    ++emitted;
  }
  Timestamp now() const override { return 0; }

  std::unique_ptr<Node> node;
  NodeContext ctx;
  std::array<Message, 16> out{};
  std::array<int, 16> ports{};
  int count = 0;
  long emitted = 0;
};

}  // namespace

TEST_CASE("allocations: three_layer and virtual_imu_gps fuse epochs without allocating", "[allocations]") {
  for (const char* plugin : {"three_layer_engine", "virtual_imu_gps"}) {
    INFO(plugin);
    Driven sim("sim_ima", "{imu_count: 5, duration: 30, gnss_rate_hz: 10}");
    Driven fusion(plugin, "{imu_count: 5}");
    auto* source = sim.node->asSource();
    const int imu_out = sim.ctx.outputPort("imu"), gnss_out = sim.ctx.outputPort("gnss"),
              truth_out = sim.ctx.outputPort("truth");
    const int init_in = fusion.ctx.inputPort("init"), gnss_in = fusion.ctx.inputPort("gnss"),
              imu_in = fusion.ctx.inputPort("imu");
    // One epoch, delivered in the executors' (time, input port) order.
    auto step = [&] {
      sim.count = 0;
      source->emitNext(sim);
      for (const auto& [from, to] : {std::pair{truth_out, init_in}, {gnss_out, gnss_in}, {imu_out, imu_in}}) {
        for (int k = 0; k < sim.count; ++k) {
          if (sim.ports[static_cast<std::size_t>(k)] == from)
            fusion.node->process(Input{to, 0, sim.out[static_cast<std::size_t>(k)]}, fusion);
        }
      }
    };
    for (int k = 0; k < 20; ++k) step();
    const long emitted_before = fusion.emitted;
    alloc_counter::start();
    for (int k = 0; k < 1000; ++k) step();
    CHECK(alloc_counter::stop() == 0);
    CHECK(fusion.emitted - emitted_before >= 1000);
  }
}

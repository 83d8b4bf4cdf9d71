// Non-conforming fusion node: stamps its output 1 ms before the input it
// answers, i.e. in the executor's past.
#include "imanav/runtime/plugin.hpp"

namespace {

class Early final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override { nav_ = ctx.outputPort("nav"); }
  void process(const imanav::Input& in, imanav::Output& out) override {
    imanav::NavSolution n;
    n.header = {in.time() - 1'000'000, seq_++};
    out.emit(nav_, n);
  }

 private:
  int nav_ = 0;
  std::uint64_t seq_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_early_node";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "0.1";
  d.summary = "node emitting before the time being processed";
  d.ports = {imanav::PortSpec::input("imu", imanav::MessageType::Imu, "IMU samples"),
             imanav::PortSpec::output("nav", imanav::MessageType::Nav, "solutions")};
  d.create_node = [] { return std::make_unique<Early>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

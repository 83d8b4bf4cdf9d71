// Non-conforming fusion node: its output depends on a process-wide counter,
// so a second instance on the same input gives different results.
#include "imanav/runtime/plugin.hpp"

namespace {

int g_instances = 0;

class Drifting final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    nav_ = ctx.outputPort("nav");
    offset_ = ++g_instances;
  }
  void process(const imanav::Input& in, imanav::Output& out) override {
    imanav::NavSolution n;
    n.header = {in.time(), seq_++};
    n.vel_enu = {1e-3 * offset_, 0.0, 0.0};
    out.emit(nav_, n);
  }

 private:
  int nav_ = 0, offset_ = 0;
  std::uint64_t seq_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_nondeterministic_node";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "0.1";
  d.summary = "node whose output depends on how many instances exist";
  d.ports = {imanav::PortSpec::inputs("imu", imanav::MessageType::Imu, "IMU samples"),
             imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "fixes", false),
             imanav::PortSpec::output("nav", imanav::MessageType::Nav, "solutions")};
  d.create_node = [] { return std::make_unique<Drifting>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

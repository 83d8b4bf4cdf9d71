// Example out-of-tree plugin: watches navigation solutions and reports,
// through a health message, when the ground speed exceeds a limit. Built
// with the node SDK (imanav/nodes/) of the installed framework.
#include <imanav/nodes/conversions.hpp>
#include <imanav/nodes/decision_reporter.hpp>
#include <imanav/runtime/plugin.hpp>

namespace {

class SpeedMonitor final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    limit_ = ctx.params.real("limit");
    id_ = ctx.id;
    out_ = ctx.outputPort("health");
  }
  void process(const imanav::Input& in, imanav::Output& out) override {
    const imanav::nav::NavState nav = imanav::nodes::toState(in.as<imanav::NavSolution>());
    const bool over = nav.vel_enu.head<2>().norm() > limit_;
    if (over == over_) return;
    over_ = over;
    out.emit(out_, imanav::nodes::healthMessage(id_, in.time(), seq_++,
                                                over ? imanav::HealthLevel::Degraded : imanav::HealthLevel::Ok, 0, 0,
                                                over ? "ground speed above limit" : "ground speed back below limit"));
  }

 private:
  double limit_ = 0;
  bool over_ = false;
  std::uint64_t seq_ = 0;
  imanav::ProducerName id_;
  int out_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "example_speed_monitor";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "reports when the horizontal speed of a solution exceeds a limit";
  d.params.real("limit").si("m/s").def(30.0).in(0, 1000).help("horizontal speed limit");
  d.ports = {imanav::PortSpec::input("nav", imanav::MessageType::Nav, "solutions to watch"),
             imanav::PortSpec::output("health", imanav::MessageType::Health, "limit crossings")};
  d.create_node = [] { return std::make_unique<SpeedMonitor>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

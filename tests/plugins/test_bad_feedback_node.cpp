// Non-conforming fusion node: answers its feedback input with an emission,
// which would break the executors' loop ordering (PortSpec::feedback).
#include "imanav/runtime/plugin.hpp"

namespace {

class FeedbackEcho final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override { nav_ = ctx.outputPort("nav"); }
  void process(const imanav::Input& in, imanav::Output& out) override {
    imanav::NavSolution n;
    n.header = {in.time(), seq_++};
    out.emit(nav_, n);  // on every input, the feedback one included
  }

 private:
  int nav_ = 0;
  std::uint64_t seq_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_feedback_node";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "0.1";
  d.summary = "node emitting while handling a feedback input";
  d.ports = {imanav::PortSpec::input("imu", imanav::MessageType::Imu, "IMU samples"),
             imanav::PortSpec::feedbackInput("reset", imanav::MessageType::Nav, "feedback"),
             imanav::PortSpec::output("nav", imanav::MessageType::Nav, "solutions")};
  d.create_node = [] { return std::make_unique<FeedbackEcho>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

// Non-conforming fusion node: buffers its inputs and emits them all from
// finish(), after downstream nodes were told the stream ended.
#include <vector>

#include "imanav/runtime/plugin.hpp"

namespace {

class LateFlush final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override { nav_ = ctx.outputPort("nav"); }
  void process(const imanav::Input& in, imanav::Output& out) override {
    out_ = &out;
    times_.push_back(in.time());
  }
  void finish() override {
    std::uint64_t seq = 0;
    for (auto t : times_) {
      imanav::NavSolution n;
      n.header = {t, seq++};
      if (out_) out_->emit(nav_, n);
    }
  }

 private:
  int nav_ = 0;
  imanav::Output* out_ = nullptr;
  std::vector<imanav::Timestamp> times_;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_finish_node";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "0.1";
  d.summary = "node emitting from finish()";
  d.ports = {imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions"),
             imanav::PortSpec::output("nav", imanav::MessageType::Nav, "the same, too late")};
  d.create_node = [] { return std::make_unique<LateFlush>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

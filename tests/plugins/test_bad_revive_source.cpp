// Non-conforming source: after reporting end of data it starts over, so
// nextTime() returns a time again (it ignores its own end of stream).
#include "imanav/runtime/plugin.hpp"

namespace {

class Revive final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override { count_ = ctx.params.integer("count"); }
  std::optional<imanav::Timestamp> nextTime() override {
    if (k_ >= count_) {
      k_ = 0;
      return std::nullopt;
    }
    return k_ * 10'000'000;
  }
  void emitNext(imanav::Output& out) override {
    imanav::ImuSample s;
    s.header = {k_ * 10'000'000, static_cast<std::uint64_t>(k_)};
    out.emit(0, s);
    ++k_;
  }

 private:
  std::int64_t count_ = 0, k_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_revive_source";
  d.kind = imanav::PluginKind::Source;
  d.version = "0.1";
  d.summary = "source that restarts after its end of data";
  d.params.integer("count").def(std::int64_t{50}).in(0, 1e6).help("epochs");
  d.ports = {imanav::PortSpec::output("imu", imanav::MessageType::Imu, "IMU samples")};
  d.create_node = [] { return std::make_unique<Revive>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

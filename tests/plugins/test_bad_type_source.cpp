// Non-conforming source: declares an IMU port but emits GNSS fixes on it
// every 10th epoch.
#include "imanav/runtime/plugin.hpp"

namespace {

class WrongType final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override { count_ = ctx.params.integer("count"); }
  std::optional<imanav::Timestamp> nextTime() override {
    if (k_ >= count_) return std::nullopt;
    return k_ * 10'000'000;
  }
  void emitNext(imanav::Output& out) override {
    const imanav::MessageHeader h{k_ * 10'000'000, static_cast<std::uint64_t>(k_)};
    if (k_ % 10 == 9) {
      imanav::GnssFix g;
      g.header = h;
      out.emit(0, g);
    } else {
      imanav::ImuSample s;
      s.header = h;
      out.emit(0, s);
    }
    ++k_;
  }

 private:
  std::int64_t count_ = 0, k_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_type_source";
  d.kind = imanav::PluginKind::Source;
  d.version = "0.1";
  d.summary = "source emitting GNSS on an IMU port";
  d.params.integer("count").def(std::int64_t{100}).in(0, 1e6).help("epochs");
  d.ports = {imanav::PortSpec::output("imu", imanav::MessageType::Imu, "IMU samples (mostly)")};
  d.create_node = [] { return std::make_unique<WrongType>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

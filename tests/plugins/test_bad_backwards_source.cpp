// Non-conforming source: every 10th epoch stamps its sample 15 ms in the
// past, so output timestamps go backwards.
#include "imanav/runtime/plugin.hpp"

namespace {

class Backwards final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override { count_ = ctx.params.integer("count"); }
  std::optional<imanav::Timestamp> nextTime() override {
    if (k_ >= count_) return std::nullopt;
    return k_ * kPeriod;
  }
  void emitNext(imanav::Output& out) override {
    imanav::ImuSample s;
    const imanav::Timestamp t = k_ * kPeriod;
    s.header = {k_ % 10 == 9 ? t - 15'000'000 : t, static_cast<std::uint64_t>(k_)};
    out.emit(0, s);
    ++k_;
  }

 private:
  static constexpr imanav::Timestamp kPeriod = 10'000'000;
  std::int64_t count_ = 0, k_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_backwards_source";
  d.kind = imanav::PluginKind::Source;
  d.version = "0.1";
  d.summary = "source whose timestamps go backwards";
  d.params.integer("count").def(std::int64_t{100}).in(0, 1e6).help("epochs");
  d.ports = {imanav::PortSpec::output("imu", imanav::MessageType::Imu, "IMU samples")};
  d.create_node = [] { return std::make_unique<Backwards>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

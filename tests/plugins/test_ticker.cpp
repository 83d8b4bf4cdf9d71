// Test source: `channels` IMU streams at `rate_hz` for `count` epochs, with
// seeded pseudo-random values, and a GNSS fix every `gnss_every` epochs.
#include <cstdint>

#include "imanav/runtime/plugin.hpp"

namespace {

class Ticker final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override {
    count_ = ctx.params.integer("count");
    channels_ = static_cast<int>(ctx.params.integer("channels"));
    period_ = imanav::fromSeconds(1.0 / ctx.params.real("rate_hz"));
    gnss_every_ = ctx.params.integer("gnss_every");
    state_ = static_cast<std::uint64_t>(ctx.params.integer("seed")) * 6364136223846793005ull + 1;
    imu_ = ctx.outputPort("imu");
    gnss_ = ctx.outputPort("gnss");
  }
  int outputChannels(int port) const override { return port == imu_ ? channels_ : -1; }
  std::optional<imanav::Timestamp> nextTime() override {
    if (k_ >= count_) return std::nullopt;
    return k_ * period_;
  }
  void emitNext(imanav::Output& out) override {
    const imanav::Timestamp t = k_ * period_;
    for (int c = 0; c < channels_; ++c) {
      imanav::ImuSample s;
      s.header = {t, static_cast<std::uint64_t>(k_)};
      s.imu_index = static_cast<std::uint32_t>(c);
      for (int i = 0; i < 3; ++i) s.specific_force[i] = next(), s.angular_rate[i] = next();
      out.emit(imu_, s, c);
    }
    if (gnss_every_ > 0 && k_ % gnss_every_ == 0) {
      imanav::GnssFix g;
      g.header = {t, static_cast<std::uint64_t>(k_ / gnss_every_)};
      g.llh = {next(), next(), next()};
      out.emit(gnss_, g);
    }
    ++k_;
  }

 private:
  double next() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state_ >> 11) * 0x1.0p-53 - 0.5;
  }
  std::int64_t count_ = 0, k_ = 0, gnss_every_ = 0;
  int channels_ = 1, imu_ = 0, gnss_ = 1;
  imanav::Timestamp period_ = 0;
  std::uint64_t state_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_ticker";
  d.kind = imanav::PluginKind::Source;
  d.version = "0.1";
  d.summary = "test source";
  d.params.integer("count").def(std::int64_t{100}).in(0, 1e9).help("epochs");
  d.params.integer("channels").def(std::int64_t{3}).in(1, 64).help("IMU streams");
  d.params.real("rate_hz").si("Hz").def(100.0).in(1e-3, 1e5).help("epoch rate");
  d.params.integer("gnss_every").def(std::int64_t{10}).atLeast(0).help("a GNSS fix every N epochs, 0 = none");
  d.params.integer("seed").def(std::int64_t{1}).help("random seed");
  d.ports = {imanav::PortSpec::outputs("imu", imanav::MessageType::Imu, "one channel per IMU"),
             imanav::PortSpec::output("gnss", imanav::MessageType::Gnss, "fixes")};
  d.create_node = [] { return std::make_unique<Ticker>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

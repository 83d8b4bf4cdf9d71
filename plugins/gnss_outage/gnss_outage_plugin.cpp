// Filter plugin `gnss_outage`: drops the GNSS fixes inside time windows given
// in YAML (a list or a periodic series, nodes/time_windows.hpp), so that an
// outage study on recorded data needs no edited file and no script. Score the
// same windows with the metrics node's identical parameters.
#include <vector>

#include "imanav/nodes/time_windows.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace fn = imanav::nodes;

class GnssOutageNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    log_ = ctx.log;
    out_port_ = ctx.outputPort("gnss");
    windows_ = fn::timeWindows(ctx);
    if (windows_.empty()) log_->warn("no outage window given: every fix passes");
    for (const auto& w : windows_) log_->info("outage [{:.3f}, {:.3f}) s", imanav::toSeconds(w.start), imanav::toSeconds(w.end));
    dropped_.assign(windows_.size(), 0);
  }

  void start() override {
    passed_ = 0;
    std::fill(dropped_.begin(), dropped_.end(), 0);
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    const imanav::Timestamp t = in.time();
    for (std::size_t k = 0; k < windows_.size(); ++k) {
      if (t >= windows_[k].start && t < windows_[k].end) {
        ++dropped_[k];
        return;
      }
    }
    ++passed_;
    out.emit(out_port_, in.message);
  }

  void finish() override {
    std::uint64_t dropped = 0;
    for (std::size_t k = 0; k < windows_.size(); ++k) {
      dropped += dropped_[k];
      if (dropped_[k] == 0) log_->warn("outage [{:.3f}, {:.3f}) s dropped no fix", imanav::toSeconds(windows_[k].start),
                                       imanav::toSeconds(windows_[k].end));
    }
    log_->info("{} fixes dropped in {} outages, {} passed", dropped, windows_.size(), passed_);
  }

 private:
  std::shared_ptr<spdlog::logger> log_;
  int out_port_ = 0;
  std::vector<fn::TimeWindow> windows_;
  std::vector<std::uint64_t> dropped_;
  std::uint64_t passed_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "gnss_outage";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "GNSS outages on any source: drops the fixes inside YAML time windows [start, end)";
  fn::declareTimeWindowParams(d.params, "outages");
  d.ports = {
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes"),
      imanav::PortSpec::output("gnss", imanav::MessageType::Gnss, "the fixes outside the outages, unchanged"),
  };
  d.create_node = [] { return std::make_unique<GnssOutageNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

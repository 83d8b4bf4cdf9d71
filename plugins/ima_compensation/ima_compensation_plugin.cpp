// Fusion plugin `ima_compensation`: layer 2 of Wang et al. 2020 (sec. II.C)
// as its own node (fusion::ImaCompensation): per epoch it takes every IMU's
// strapdown solution and the layer-1 estimates X_s hat, decides which IMUs
// stay in the array (fusion::FaultDetector), fuses them by eq. (22) and, at
// the epoch of a GNSS fix, refreshes the offset dY of eq. (21). It emits
// Y_IMA hat (eq. 22) on `ima` and Y*_IMA = Y_IMA hat - dY (eq. 23) on
// `compensated`, which the joint layer predicts and updates about.
// Without a GNSS connection it is the "IMA without GPS compensation" baseline.
#include <array>
#include <bitset>
#include <cmath>
#include <cstdio>
#include <optional>

#include "imanav/fusion/compensation_layer.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/decision_reporter.hpp"
#include "imanav/nodes/epoch_joiner.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::nodes;

class ImaCompensationNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    compensated_producer_ = ctx.id + ".compensated";
    reference_producer_ = ctx.id + ".reference";
    log_ = ctx.log;
    gnss_port_ = ctx.inputPort("gnss");
    nav_in_ = ctx.inputPort("nav");
    local_in_ = ctx.inputPort("local");
    reset_port_ = ctx.inputPort("reset");
    ima_port_ = ctx.outputPort("ima");
    compensated_port_ = ctx.outputPort("compensated");
    reference_port_ = ctx.outputPort("reference");
    fusion::CompensationLayerConfig c;
    c.imu_count = n_ = static_cast<int>(p.integer("imu_count"));
    reporter_.configure(producer_, log_, ctx.outputPort("health"), n_);
    c.reference_imu = fn::referenceImu(ctx, n_);
    c.compensation.eq22 = p.text("eq22") == "as_printed" ? fusion::Eq22Mode::kAsPrinted : fusion::Eq22Mode::kCentroid;
    c.compensation.offset = p.text("offset") == "hold" ? fusion::OffsetMode::kHoldRaw : fusion::OffsetMode::kFeedback;
    c.fault = fn::faultConfig(p);
    c.switch_reference = p.flag("switch_reference");
    configured_reference_ = c.reference_imu;
    layer_.emplace(c);
    log_->info("{} IMUs, reference {}, eq. (22) {}, offset {}", n_, c.reference_imu, p.text("eq22"), p.text("offset"));
  }

  void start() override {
    layer_->reset();
    reporter_.reset();
    lost_nav_.reset();
    lost_local_.reset();
    channel_imu_.fill(-1);
    joiner_.clear();
    updateNeeds();
    primed_ = false;
    seq_ = fixes_ = reference_seq_ = 0;
    warned_ = false;
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == reset_port_) {
      const auto& n = in.as<imanav::NavSolution>();
      if (!primed_ && (n.flags & imanav::kNavInitialState)) {
        // The array starts at the joint filter's initial state (no truth):
        // every IMU there, eq. (22) over them, ready for the next fix.
        for (int i = 0; i < n_; ++i) layer_->setSolution(i, fn::toState(n));
        layer_->fuse();
        primed_ = true;
        return;
      }
      layer_->recentre(fn::toState(n));  // the closed-loop feedback removed dY
      return;
    }
    if (in.port == gnss_port_) {
      // Declared first: a fix stamped t is held until the epoch t is complete;
      // before the priming epoch the array is not ready.
      if (primed_) layer_->holdFix(fn::toMeasurement(in.as<imanav::GnssFix>()));
      return;
    }
    joiner_.at(in.time());
    primed_ = true;
    int part = -1;
    if (in.port == nav_in_) {
      if (!accept(in.channel, "nav channel")) return;
      layer_->setSolution(in.channel, fn::toState(in.as<imanav::NavSolution>()));
      part = navPart(in.channel);
    } else if (in.port == local_in_) {
      const auto& e = in.as<imanav::ErrorStateEstimate>();
      const int i = static_cast<int>(e.imu_index);
      if (!accept(i, "local estimate of IMU") || i == layer_->reference()) return;
      if (in.channel < fusion::kMaxImus) channel_imu_[static_cast<std::size_t>(in.channel)] = i;
      layer_->setLocal(i, e.valid && e.dim == 9 && std::isfinite(e.nis), e.x.head<9>(), e.nis);
      part = localPart(i);
    }
    if (part >= 0 && joiner_.add(part)) runEpoch(out);
  }

  // A producer in another process was lost (docs/distributed.md): its IMU
  // leaves the array at once, whatever the fault settings, and the epochs
  // stop waiting for it; it comes back when its producer does.
  void inputEnded(int port, int channel) override { setLost(port, channel, true); }
  void inputResumed(int port, int channel) override { setLost(port, channel, false); }

  void finish() override {
    if (joiner_.incomplete() > 1)
      log_->warn("{} incomplete epochs skipped (the first, priming epoch not counted)", joiner_.incomplete() - 1);
    log_->info("{} epochs fused, {} GNSS fixes entered eq. (21)", seq_, fixes_);
    if (layer_->pendingFix().replaced() > 0)
      log_->warn("{} GNSS fixes replaced by a newer one before their epoch", layer_->pendingFix().replaced());
  }

 private:
  static int navPart(int imu) { return imu; }
  static int localPart(int imu) { return fusion::kMaxImus + imu; }

  bool accept(int i, const char* what) {
    if (i >= 0 && i < n_) return true;
    if (!warned_) log_->warn("{} {} ignored (imu_count {})", what, i, n_);
    warned_ = true;
    return false;
  }

  // Every solution and every layer-1 estimate of the epoch, the lost ones
  // excepted; no estimate of the reference nor of the configured reference
  // (no local filter runs for it; after a switch it is excluded).
  void updateNeeds() {
    for (int i = 0; i < n_; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      joiner_.need(navPart(i), !lost_nav_.test(k));
      joiner_.need(localPart(i), i != layer_->reference() && i != configured_reference_ && !lost_local_.test(k));
    }
  }

  // The reference IMU was found at fault: switch (and tell the
  // reference_selector on `reference`), or say why the others stay fused
  // against it.
  void referenceFault(imanav::Timestamp t, imanav::Output& out) {
    const int old = layer_->reference();
    const int now = layer_->switchReference();
    if (now < 0) {
      log_->warn("{:.3f} s: the reference IMU {} is excluded; the others stay fused through their relative errors "
                 "({})", t * 1e-9, old,
                 layer_->switchesReference() ? "no other IMU qualifies as reference"
                                             : "switch_reference is off: route the local filters' reference through a "
                                               "reference_selector node to allow it");
      return;
    }
    updateNeeds();
    log_->warn("{:.3f} s: reference IMU {} isolated, IMU {} is the reference now", t * 1e-9, old, now);
    imanav::NavSolution r;
    fn::fillSolution(r, layer_->solution(now));
    r.header = {t, reference_seq_++};
    r.producer = reference_producer_;
    r.flags = imanav::kNavHasAttitude | imanav::kNavReferenceSwitched;
    r.imus_used = 1;
    r.imus_mask = std::uint64_t{1} << now;
    out.emit(reference_port_, imanav::Message(r));
  }

  void setLost(int port, int channel, bool lost) {
    int imu = -1;
    if (port == nav_in_) imu = channel;
    else if (port == local_in_ && channel < fusion::kMaxImus) imu = channel_imu_[static_cast<std::size_t>(channel)];
    if (imu < 0 || imu >= n_) {
      log_->warn("input {} channel {} {}, but no IMU is known for it", port == nav_in_ ? "nav" : "local", channel,
                 lost ? "lost" : "back");
      return;
    }
    const std::size_t k = static_cast<std::size_t>(imu);
    std::bitset<fusion::kMaxImus>& set = port == nav_in_ ? lost_nav_ : lost_local_;
    set.set(k, lost);
    updateNeeds();
    const imanav::Timestamp t = joiner_.time();
    if (lost) {
      std::array<char, fusion::kReasonSize> detail{};
      std::snprintf(detail.data(), detail.size(), "its %s producer was lost (process gone)",
                    port == nav_in_ ? "mechanization" : "local filter");
      layer_->markLost(imu, t, detail.data());
      log_->warn("{:.3f} s: IMU {} leaves the array: {}", t * 1e-9, imu, detail.data());
    } else if (!lost_nav_.test(k) && !lost_local_.test(k)) {
      layer_->readmit(imu);
      reporter_.forget(imu);
      log_->warn("{:.3f} s: IMU {} rejoins the array", t * 1e-9, imu);
    }
  }

  void runEpoch(imanav::Output& out) {
    const imanav::Timestamp t = joiner_.time();
    if (layer_->assessLocalUpdates(t)) referenceFault(t, out);
    if (layer_->checkArray(t) == layer_->reference()) referenceFault(t, out);
    const int used = layer_->includedCount();
    reporter_.exclusions(t, used, [&](int i) -> const fusion::ImuHealth& { return layer_->health(i); }, out);

    std::uint32_t flags = imanav::kNavHasAttitude | (used < n_ ? imanav::kNavDegraded : 0u);
    if (layer_->fuseEpoch(t)) {  // eqs. (22), (21)
      flags |= imanav::kNavOffsetUpdated;
      ++fixes_;
    }
    const std::uint64_t mask = fn::imuMask(layer_->included(), n_);
    imanav::NavSolution ima;
    fn::fillSolution(ima, layer_->fused());
    ima.header = {t, seq_};
    ima.producer = producer_;
    ima.flags = flags & ~static_cast<std::uint32_t>(imanav::kNavOffsetUpdated);
    ima.imus_used = static_cast<std::uint32_t>(used);
    ima.imus_mask = mask;
    out.emit(ima_port_, imanav::Message(ima));

    imanav::NavSolution comp = ima;
    fn::fillSolution(comp, layer_->compensated());  // eq. (23)
    comp.header = {t, seq_++};
    comp.producer = compensated_producer_;
    comp.flags = flags;
    out.emit(compensated_port_, imanav::Message(comp));
  }

  std::string id_;
  imanav::ProducerName producer_, compensated_producer_, reference_producer_;
  std::shared_ptr<spdlog::logger> log_;
  int gnss_port_ = 0, nav_in_ = 1, local_in_ = 2, reset_port_ = 3;
  int ima_port_ = 0, compensated_port_ = 1, reference_port_ = 3;
  int configured_reference_ = 0;
  fn::DecisionReporter reporter_;
  int n_ = 5;
  std::optional<fusion::CompensationLayer> layer_;
  fn::EpochJoiner joiner_;
  std::bitset<fusion::kMaxImus> lost_nav_, lost_local_;
  std::array<int, fusion::kMaxImus> channel_imu_{};
  bool primed_ = false, warned_ = false;
  std::uint64_t seq_ = 0, fixes_ = 0, reference_seq_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ima_compensation";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Layer 2: IMA fusion (eq. 22) and GNSS compensation (eqs. 21, 23)";
  auto& s = d.params;
  s.integer("imu_count").def(std::int64_t{5}).in(2, fusion::kMaxImus).help("IMUs in the array (S + 1); each epoch waits for all");
  fn::declareReferenceImuParam(s);
  s.text("eq22").def(std::string("centroid")).oneOf({"centroid", "as_printed"})
      .help("centroid: mean of all included solutions; as_printed: the printed eq. (22), mean over s != reference of Y_s - X_s (docs/paper-mapping.md)");
  s.text("offset").def(std::string("feedback")).oneOf({"feedback", "hold"})
      .help("feedback: dY only reported (the joint layer's feedback compensates); hold: eq. (23) with dY held between fixes");
  fn::declareFaultParams(s);
  s.flag("switch_reference").def(false)
      .help("switch to another reference IMU when the reference is isolated; needs the local filters' reference "
            "through a reference_selector fed by `reference` (configs/paper/three_layer.yaml)");
  // `gnss` first: a fix stamped t arrives before the solutions of epoch t.
  d.ports = {
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes for eq. (21); unconnected: no compensation", false),
      imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "strapdown solution of every IMU; channel k = IMU k (nav[k])"),
      imanav::PortSpec::inputs("local", imanav::MessageType::ErrorState, "layer-1 estimates of every IMU s != reference"),
      imanav::PortSpec::feedbackInput("reset", imanav::MessageType::Nav, "feedback: the IMUs were re-centred, dY = 0"),
      imanav::PortSpec::output("ima", imanav::MessageType::Nav, "Y_IMA hat (eq. 22) with the IMUs used (imus_mask)"),
      imanav::PortSpec::output("compensated", imanav::MessageType::Nav,
                               "Y*_IMA (eq. 23), producer <id>.compensated; flag offset_updated when a fix entered eq. (21)"),
      imanav::PortSpec::output("health", imanav::MessageType::Health, "one message per IMU exclusion"),
      imanav::PortSpec::output("reference", imanav::MessageType::Nav,
                               "switch_reference: the new reference IMU's solution (imus_mask) when the reference is switched"),
  };
  d.create_node = [] { return std::make_unique<ImaCompensationNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

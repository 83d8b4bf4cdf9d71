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
#include <optional>
#include <vector>

#include "fusion_node_common.hpp"
#include "imanav/fusion/compensation.hpp"
#include "imanav/fusion/fault_detector.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::fusion_nodes;
using imanav::ConfigError;

class ImaCompensationNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    compensated_producer_ = ctx.id + ".compensated";
    log_ = ctx.log;
    gnss_port_ = ctx.inputPort("gnss");
    nav_in_ = ctx.inputPort("nav");
    local_in_ = ctx.inputPort("local");
    reset_port_ = ctx.inputPort("reset");
    ima_port_ = ctx.outputPort("ima");
    compensated_port_ = ctx.outputPort("compensated");
    n_ = static_cast<int>(p.integer("imu_count"));
    reporter_.configure(producer_, log_, ctx.outputPort("health"), n_);
    ref_ = static_cast<int>(p.integer("reference_imu"));
    if (ref_ >= n_) {
      throw ConfigError(p.where("reference_imu"), "node '" + id_ + "': reference_imu beyond imu_count",
                        "reference_imu is an IMU index 0..imu_count-1");
    }
    fusion::CompensationConfig c;
    c.eq22 = p.text("eq22") == "literal" ? fusion::Eq22Mode::kLiteral : fusion::Eq22Mode::kCentroid;
    c.offset = p.text("offset") == "hold" ? fusion::OffsetMode::kHoldRaw : fusion::OffsetMode::kFeedback;
    compensation_.emplace(n_, ref_, c);
    faults_.emplace(n_, fn::faultConfig(p));
    nav_.assign(static_cast<std::size_t>(n_), nav::NavState{});
    xhat_.assign(static_cast<std::size_t>(n_), fusion::Vector9d::Zero());
    metric_.assign(static_cast<std::size_t>(n_), fusion::Vector9d::Zero());
    nis_.assign(static_cast<std::size_t>(n_), 0.0);
    health_.assign(static_cast<std::size_t>(n_), fusion::ImuHealth{});
    log_->info("{} IMUs, reference {}, eq. (22) {}, offset {}", n_, ref_, p.text("eq22"), p.text("offset"));
  }

  void start() override {
    std::fill(health_.begin(), health_.end(), fusion::ImuHealth{});
    faults_->clearWindows();
    compensation_->clearOffset();
    for (int i = 0; i < n_; ++i) included_[static_cast<std::size_t>(i)] = true;
    navs_.reset();
    locals_.reset();
    reporter_.reset();
    lost_nav_.reset();
    lost_local_.reset();
    channel_imu_.fill(-1);
    has_pending_ = primed_ = false;
    seq_ = incomplete_ = fixes_ = 0;
    warned_ = false;
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == reset_port_) {
      compensation_->clearOffset();  // the closed-loop feedback removed dY
      return;
    }
    if (in.port == gnss_port_) {
      // Declared first: a fix stamped t is held until the epoch t is complete;
      // before the priming epoch the array is not ready (ThreeLayerEngine).
      if (!primed_) return;
      pending_ = fn::toMeasurement(in.as<imanav::GnssFix>());
      has_pending_ = true;
      return;
    }
    const imanav::Timestamp t = in.time();
    if ((navs_.any() || locals_.any()) && t != epoch_t_) closeIncomplete();
    epoch_t_ = t;
    primed_ = true;
    if (in.port == nav_in_) {
      if (!accept(in.channel, "nav channel")) return;
      nav_[static_cast<std::size_t>(in.channel)] = fn::toState(in.as<imanav::NavSolution>());
      navs_.set(static_cast<std::size_t>(in.channel));
    } else if (in.port == local_in_) {
      const auto& e = in.as<imanav::ErrorStateEstimate>();
      const int i = static_cast<int>(e.imu_index);
      if (!accept(i, "local estimate of IMU") || i == ref_) return;
      if (in.channel < fusion::kMaxImus) channel_imu_[static_cast<std::size_t>(in.channel)] = i;
      local_ok_[static_cast<std::size_t>(i)] = e.valid && e.dim == 9 && std::isfinite(e.nis);
      if (local_ok_[static_cast<std::size_t>(i)]) xhat_[static_cast<std::size_t>(i)] = e.x.head<9>();
      nis_[static_cast<std::size_t>(i)] = e.nis;
      locals_.set(static_cast<std::size_t>(i));
    }
    if (!epochComplete()) return;
    navs_.reset();
    locals_.reset();
    runEpoch(out);
  }

  // A producer in another process was lost (docs/distributed.md): its IMU
  // leaves the array at once, whatever the fault settings, and the epochs
  // stop waiting for it; it comes back when its producer does.
  void inputEnded(int port, int channel) override { setLost(port, channel, true); }
  void inputResumed(int port, int channel) override { setLost(port, channel, false); }

  void finish() override {
    if (incomplete_ > 1) log_->warn("{} incomplete epochs skipped (the first, priming epoch not counted)", incomplete_ - 1);
    log_->info("{} epochs fused, {} GNSS fixes entered eq. (21)", seq_, fixes_);
  }

 private:
  bool accept(int i, const char* what) {
    if (i >= 0 && i < n_) return true;
    if (!warned_) log_->warn("{} {} ignored (imu_count {})", what, i, n_);
    warned_ = true;
    return false;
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
    fusion::ImuHealth& h = health_[k];
    if (lost) {
      h.included = false;
      h.reason = fusion::ExclusionReason::kFilterFailure;
      h.excluded_at = epoch_t_;
      std::snprintf(h.detail.data(), h.detail.size(), "its %s producer was lost (process gone)",
                    port == nav_in_ ? "mechanization" : "local filter");
      log_->warn("{:.3f} s: IMU {} leaves the array: {}", epoch_t_ * 1e-9, imu, h.detail.data());
    } else if (!lost_nav_.test(k) && !lost_local_.test(k)) {
      h = fusion::ImuHealth{};
      reporter_.forget(imu);
      log_->warn("{:.3f} s: IMU {} rejoins the array", epoch_t_ * 1e-9, imu);
    }
  }

  // All solutions and layer-1 estimates of the epoch are in, the lost ones excepted.
  bool epochComplete() const {
    std::bitset<fusion::kMaxImus> need_local;
    for (int i = 0; i < n_; ++i)
      if (i != ref_ && !lost_local_.test(static_cast<std::size_t>(i))) need_local.set(static_cast<std::size_t>(i));
    std::bitset<fusion::kMaxImus> need_nav;
    for (int i = 0; i < n_; ++i)
      if (!lost_nav_.test(static_cast<std::size_t>(i))) need_nav.set(static_cast<std::size_t>(i));
    return (navs_ & need_nav) == need_nav && (locals_ & need_local) == need_local;
  }

  // The first epoch of the mechanizations only primes them (no layer-1
  // estimates); later gaps are counted.
  void closeIncomplete() {
    ++incomplete_;
    navs_.reset();
    locals_.reset();
  }

  void runEpoch(imanav::Output& out) {
    // Layer-1 outcome -> faulty-IMU decisions (as ThreeLayerEngine::runLocalLayer).
    const nav::NavState& ref = nav_[static_cast<std::size_t>(ref_)];
    for (int i = 0; i < n_; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      if (i == ref_ || !health_[k].included || !local_ok_[k]) continue;
      metric_[k] = fusion::metricError(xhat_[k], ref.llh);
    }
    if (faults_->assessLocalUpdates(ref_, local_ok_.data(), nis_.data(), epoch_t_, health_))
      log_->warn("{:.3f} s: the reference IMU {} is excluded; the others stay fused through their relative errors "
                 "(the layered graph cannot rewire the local filters to a new reference)", epoch_t_ * 1e-9, ref_);
    metric_[static_cast<std::size_t>(ref_)].setZero();
    faults_->checkArray(metric_.data(), epoch_t_, health_);
    int used = 0;
    for (int i = 0; i < n_; ++i) {
      included_[static_cast<std::size_t>(i)] = health_[static_cast<std::size_t>(i)].included;
      used += included_[static_cast<std::size_t>(i)] ? 1 : 0;
    }
    reporter_.exclusions(epoch_t_, used, [&](int i) -> const fusion::ImuHealth& { return health_[static_cast<std::size_t>(i)]; },
                         out);

    const nav::NavState& y_hat = compensation_->fuse(nav_.data(), xhat_.data(), included_.data());  // eq. (22)
    std::uint32_t flags = imanav::kNavHasAttitude | (used < n_ ? imanav::kNavDegraded : 0u);
    if (has_pending_ && pending_.t <= epoch_t_) {
      has_pending_ = false;
      nav::NavState gps = y_hat;
      gps.llh = pending_.llh;
      gps.vel_enu = pending_.vel_enu;
      compensation_->updateOffset(nav_.data(), included_.data(), gps);  // eq. (21)
      flags |= imanav::kNavOffsetUpdated;
      ++fixes_;
    }
    const std::uint64_t mask = fn::imuMask(included_.data(), n_);
    imanav::NavSolution ima;
    fn::fillSolution(ima, y_hat);
    ima.header = {epoch_t_, seq_};
    ima.producer = producer_;
    ima.flags = flags & ~static_cast<std::uint32_t>(imanav::kNavOffsetUpdated);
    ima.imus_used = static_cast<std::uint32_t>(used);
    ima.imus_mask = mask;
    out.emit(ima_port_, imanav::Message(ima));

    imanav::NavSolution comp = ima;
    fn::fillSolution(comp, compensation_->compensated());  // eq. (23)
    comp.header = {epoch_t_, seq_++};
    comp.producer = compensated_producer_;
    comp.flags = flags;
    out.emit(compensated_port_, imanav::Message(comp));
  }

  std::string id_;
  imanav::ProducerName producer_, compensated_producer_;
  std::shared_ptr<spdlog::logger> log_;
  int gnss_port_ = 0, nav_in_ = 1, local_in_ = 2, reset_port_ = 3;
  int ima_port_ = 0, compensated_port_ = 1;
  fn::DecisionReporter reporter_;
  int n_ = 5, ref_ = 0;
  std::optional<fusion::ImaCompensation> compensation_;
  std::optional<fusion::FaultDetector> faults_;
  std::vector<nav::NavState> nav_;
  std::vector<fusion::Vector9d> xhat_, metric_;
  std::vector<double> nis_;
  std::vector<fusion::ImuHealth> health_;
  std::array<bool, fusion::kMaxImus> included_{}, local_ok_{};
  std::bitset<fusion::kMaxImus> navs_, locals_, lost_nav_, lost_local_;
  std::array<int, fusion::kMaxImus> channel_imu_{};
  nav::GnssMeasurement pending_;
  imanav::Timestamp epoch_t_ = 0;
  bool has_pending_ = false, primed_ = false, warned_ = false;
  std::uint64_t seq_ = 0, incomplete_ = 0, fixes_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ima_compensation";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Layer 2: IMA fusion (eq. 22) and GNSS compensation (eqs. 21, 23)";
  auto& s = d.params;
  s.integer("imu_count").def(std::int64_t{5}).in(2, fusion::kMaxImus).help("IMUs in the array (S + 1); each epoch waits for all");
  s.integer("reference_imu").def(std::int64_t{0}).in(0, fusion::kMaxImus - 1).help("reference IMU of layer 1 (sec. II.B)");
  s.text("eq22").def(std::string("centroid")).oneOf({"centroid", "literal"})
      .help("centroid: mean of all included solutions; literal: mean over s != reference of Y_s - X_s (docs/paper-mapping.md)");
  s.text("offset").def(std::string("feedback")).oneOf({"feedback", "hold"})
      .help("feedback: dY only reported (the joint layer's feedback compensates); hold: eq. (23) with dY held between fixes");
  fn::declareFaultParams(s);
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
  };
  d.create_node = [] { return std::make_unique<ImaCompensationNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

// Fusion plugin `reference_selector`: the reference IMU's solution for the
// layer-1 local filters (sec. II.B: any IMU may be the reference). It joins
// the strapdown solutions of every IMU of an epoch and passes on the one of
// the current reference. When layer 2 isolates the reference and switches
// (ima_compensation's `reference` output, a feedback input here), the next
// epochs carry the new reference's solution, the first of them flagged
// reference_switched, on which every local filter restarts from the measured
// difference (fusion::LocalLayer::step). This is what lets the layered graph
// switch the reference as ThreeLayerEngine does, without rewiring.
#include <cstdint>

#include "imanav/fusion/decisions.hpp"
#include "imanav/nodes/epoch_joiner.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace fn = imanav::nodes;

class ReferenceSelectorNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    log_ = ctx.log;
    nav_port_ = ctx.inputPort("nav");
    select_port_ = ctx.inputPort("select");
    out_port_ = ctx.outputPort("reference");
    n_ = static_cast<int>(p.integer("imu_count"));
    configured_ = fn::referenceImu(ctx, n_);
  }

  void start() override {
    reference_ = configured_;
    switched_ = false;
    joiner_.clear();
    for (int i = 0; i < n_; ++i) joiner_.need(i);
    seq_ = switches_ = 0;
    warned_ = false;
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == select_port_) {
      select(in.as<imanav::NavSolution>());
      return;
    }
    if (in.channel >= n_) {
      if (!warned_) log_->warn("nav channel {} ignored (imu_count {})", in.channel, n_);
      warned_ = true;
      return;
    }
    joiner_.at(in.time());
    if (in.channel == reference_) current_ = in.as<imanav::NavSolution>();
    if (!joiner_.add(in.channel)) return;
    imanav::NavSolution r = current_;
    r.header.seq = seq_++;
    r.producer = producer_;
    r.imus_mask = std::uint64_t{1} << reference_;
    if (switched_) r.flags |= imanav::kNavReferenceSwitched;
    switched_ = false;
    out.emit(out_port_, imanav::Message(r));
  }

  void finish() override {
    if (joiner_.incomplete() > 0) log_->warn("{} incomplete epochs skipped", joiner_.incomplete());
    log_->info("{} epochs, reference IMU {} ({} switches)", seq_, reference_, switches_);
  }

 private:
  void select(const imanav::NavSolution& s) {
    if (s.imus_mask == 0 || (s.imus_mask & (s.imus_mask - 1)) != 0) {
      log_->warn("{:.3f} s: a selection must name one IMU in imus_mask (got {:#x}); ignored", s.header.t * 1e-9, s.imus_mask);
      return;
    }
    int i = 0;
    while (((s.imus_mask >> i) & 1u) == 0) ++i;
    if (i >= n_ || i == reference_) return;
    log_->warn("{:.3f} s: reference IMU {} -> {}", s.header.t * 1e-9, reference_, i);
    reference_ = i;
    switched_ = true;
    ++switches_;
  }

  std::string id_;
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int nav_port_ = 0, select_port_ = 1, out_port_ = 0;
  int n_ = 5, configured_ = 0, reference_ = 0;
  imanav::NavSolution current_;
  imanav::nodes::EpochJoiner joiner_;
  bool switched_ = false, warned_ = false;
  std::uint64_t seq_ = 0, switches_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "reference_selector";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Layer 1's reference IMU: passes on its solution, switches when layer 2 isolates it";
  auto& s = d.params;
  s.integer("imu_count").def(std::int64_t{5}).in(1, imanav::fusion::kMaxImus).help("IMUs in the array; each epoch waits for all");
  fn::declareReferenceImuParam(s);
  d.ports = {
      imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "strapdown solution of every IMU; channel k = IMU k"),
      imanav::PortSpec::feedbackInput("select", imanav::MessageType::Nav,
                                      "the new reference (imus_mask names it): ima_compensation's `reference`"),
      imanav::PortSpec::output("reference", imanav::MessageType::Nav,
                               "the reference IMU's solution at every epoch (imus_mask: which; flag reference_switched at a switch)"),
  };
  d.create_node = [] { return std::make_unique<ReferenceSelectorNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

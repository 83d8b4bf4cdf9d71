// Test fusion node whose output depends on the exact order of its inputs:
// a running, order-sensitive mix of everything it received. Its `fix`
// output answers `gnss` as the joint filter's feedback does: a fix is held
// and answered with the mix at the first later input.
#include "imanav/runtime/plugin.hpp"

namespace {

class Mixer final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    gain_ = ctx.params.real("gain");
    name_ = ctx.id;
    nav_ = ctx.outputPort("nav");
    fix_ = ctx.outputPort("fix");
    gnss_ = ctx.inputPort("gnss");
    feedback_ = ctx.inputPort("feedback");
    emit_on_feedback_ = ctx.params.flag("emit_on_feedback");
    owe_nothing_ = ctx.params.flag("owe_nothing");
  }
  bool owesAnswer(int) const override { return held_ && !owe_nothing_; }
  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == feedback_) {  // state only; emitting here is a fault
      acc_ = 0.5 * acc_ + 0.25 * in.as<imanav::NavSolution>().vel_enu.x();
      if (emit_on_feedback_) emitMix(in.time(), 0.0, in.channel, out);
      return;
    }
    double v = 0;
    if (const auto* s = std::get_if<imanav::ImuSample>(&in.message)) {
      v = s->specific_force.sum() + 0.5 * s->angular_rate.sum() + s->imu_index;
    } else if (const auto* g = std::get_if<imanav::GnssFix>(&in.message)) {
      v = 10.0 * g->llh.sum();
    } else if (const auto* n = std::get_if<imanav::NavSolution>(&in.message)) {
      v = n->vel_enu.sum();
    }
    acc_ = acc_ * gain_ + v + 0.001 * (in.port * 7 + in.channel);
    emitMix(in.time(), v, in.channel, out);
    if (in.port == gnss_) {
      held_ = true;
      held_t_ = in.time();
    } else if (held_ && in.time() > held_t_) {
      held_ = false;
      imanav::NavSolution o;
      o.header = {in.time(), fix_seq_++};
      o.producer.assign(name_);
      o.vel_enu = {acc_, 0.0, 0.0};
      out.emit(fix_, o);
    }
  }

 private:
  void emitMix(imanav::Timestamp t, double v, int channel, imanav::Output& out) {
    imanav::NavSolution o;
    o.header = {t, seq_++};
    o.producer.assign(name_);
    o.vel_enu = {acc_, v, static_cast<double>(channel)};
    out.emit(nav_, o);
  }

  bool emit_on_feedback_ = false, owe_nothing_ = false, held_ = false;
  imanav::Timestamp held_t_ = 0;
  std::uint64_t fix_seq_ = 0;
  int feedback_ = 3, gnss_ = 1, fix_ = 1;
  double gain_ = 0.9, acc_ = 0;
  std::uint64_t seq_ = 0;
  std::string name_;
  int nav_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_mixer";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "0.1";
  d.summary = "order-sensitive test node";
  d.params.real("gain").def(0.9).in(0, 1).help("memory of the running mix");
  d.params.flag("emit_on_feedback").def(false).help("misbehave: emit while handling a feedback input");
  d.params.flag("owe_nothing").def(false).help("misbehave: say no answer is owed while a fix is held");
  d.ports = {imanav::PortSpec::inputs("imu", imanav::MessageType::Imu, "IMU streams", false),
             imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "fixes", false),
             imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions", false),
             imanav::PortSpec::feedbackInput("feedback", imanav::MessageType::Nav, "mixed into the state, no output"),
             imanav::PortSpec::output("nav", imanav::MessageType::Nav, "the mix"),
             imanav::PortSpec::output("fix", imanav::MessageType::Nav, "the mix at the first input after a fix")
                 .answering("gnss")};
  d.create_node = [] { return std::make_unique<Mixer>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

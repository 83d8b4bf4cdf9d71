// Fusion plugin `gps_only`: every GNSS fix as a navigation solution (no
// attitude), so that GPS alone is scored by the same metrics as the fusion
// pipelines (the paper's "GPS" column of Table 2).
#include <cmath>

#include "imanav/nav/earth.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

class GpsOnlyNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    producer_ = ctx.id;
    log_ = ctx.log;
    nav_port_ = ctx.outputPort("nav");
  }

  void start() override { seq_ = invalid_ = 0; }

  void process(const imanav::Input& in, imanav::Output& out) override {
    const auto& f = in.as<imanav::GnssFix>();
    if (!f.valid || !f.llh.allFinite()) {
      ++invalid_;
      return;
    }
    imanav::NavSolution n;
    n.header = {f.header.t, seq_++};
    n.producer = producer_;
    n.llh = f.llh;
    if (f.has_velocity) n.vel_enu = f.vel_enu;
    // The fix's sigmas in the [phi dV dL dlambda dh] layout (dL, dlambda in rad).
    const double rm = imanav::nav::meridianRadius(f.llh.x()) + f.llh.z();
    const double rn = (imanav::nav::normalRadius(f.llh.x()) + f.llh.z()) * std::cos(f.llh.x());
    for (int k = 0; k < 3; ++k) n.covariance(3 + k, 3 + k) = f.vel_std_enu[k] * f.vel_std_enu[k];
    n.covariance(6, 6) = std::pow(f.pos_std_enu.y() / rm, 2);
    n.covariance(7, 7) = std::pow(f.pos_std_enu.x() / rn, 2);
    n.covariance(8, 8) = f.pos_std_enu.z() * f.pos_std_enu.z();
    n.flags = imanav::kNavGnssAided | imanav::kNavHasCovariance;
    n.imus_used = 0;
    out.emit(nav_port_, imanav::Message(n));
  }

  void finish() override {
    if (invalid_ > 0) log_->warn("{} invalid fixes skipped", invalid_);
    log_->info("{} fixes passed through", seq_);
  }

 private:
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int nav_port_ = 0;
  std::uint64_t seq_ = 0, invalid_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "gps_only";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "GPS alone: each valid GNSS fix passed through as a solution without attitude";
  d.ports = {
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes"),
      imanav::PortSpec::output("nav", imanav::MessageType::Nav, "the fix's position and velocity at its time"),
  };
  d.create_node = [] { return std::make_unique<GpsOnlyNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

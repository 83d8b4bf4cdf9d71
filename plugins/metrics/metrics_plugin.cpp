// Sink plugin `metrics`: compares every navigation solution with the truth
// and writes the error magnitudes of the paper's eq. (29): RMSE, maximum and
// final value per pipeline into summary.json, and error time series.
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "imanav/base/atomic_file.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/initial_state_params.hpp"
#include "imanav/nodes/time_windows.hpp"
#include "imanav/runtime/plugin.hpp"
#include "pipeline_metrics.hpp"
#include "truth_buffer.hpp"

namespace imanav::metrics {

namespace {

using nodes::toState;

class Metrics final : public Node {
 public:
  void configure(NodeContext& ctx) override {
    log_ = ctx.log;
    skip_until_ = fromSeconds(ctx.params.real("skip_initial"));
    windows_ = nodes::timeWindows(ctx);
    if (!ctx.output_dir.empty()) {
      summary_path_ = (std::filesystem::path(ctx.output_dir) / ctx.params.text("summary")).string();
      if (ctx.params.flag("series")) {
        series_dir_ = (std::filesystem::path(ctx.output_dir) / "errors").string();
        std::filesystem::create_directories(series_dir_);
      }
    }
    truth_port_ = ctx.inputPort("truth");
    if (ctx.params.has("reference_lever_arm")) {
      const auto& v = nodes::threeValues(ctx.params, "reference_lever_arm", "write [x, y, z] in reference_body_frame");
      lever_arm_ = ctx.params.text("reference_body_frame") == "frd" ? Eigen::Vector3d(v[1], v[0], -v[2])  // F R D -> R F U
                                                                    : Eigen::Vector3d(v[0], v[1], v[2]);
      log_->info("solutions moved by the lever arm (R F U) [{}, {}, {}] m to the reference point", lever_arm_.x(),
                 lever_arm_.y(), lever_arm_.z());
    }
  }

  void process(const Input& in, Output&) override {
    const auto& n = in.as<NavSolution>();
    if (in.port == truth_port_) {
      truth_.push(toState(n));
      // A reference without attitude (e.g. an RTK solution) scores none, one
      // without velocity (an RTKLIB .pos without velocity columns) no velocity.
      truth_attitude_ = (n.flags & kNavHasAttitude) != 0;
      truth_velocity_ = (n.flags & kNavNoVelocity) == 0;
      return;
    }
    PipelineMetrics& p = pipeline(std::string(n.producer.view()));
    if (n.flags & kNavDegraded) p.countDegraded();
    p.countGnss(n.header.t, n.flags);
    if (n.header.t < skip_until_ || !inWindows(n.header.t)) return;
    const auto truth = truth_.at(n.header.t);
    if (!truth) {
      p.countUnmatched();
      return;
    }
    nav::NavState solution = toState(n);
    // The solution at the point the reference describes (its position only:
    // the velocity of that point would need the angular rate).
    if (!lever_arm_.isZero())
      solution.llh += nav::enuToLlhDelta(solution.llh, solution.q_nb.toRotationMatrix() * lever_arm_);
    p.add(n.header.t, nav::navError(solution, *truth), truth_attitude_ && (n.flags & kNavHasAttitude) != 0,
          truth_velocity_ && (n.flags & kNavNoVelocity) == 0);
  }

  void finish() override {
    std::string json = "{\"pipelines\": {";
    bool first = true;
    for (const auto& [name, p] : pipelines_) {
      json += std::string(first ? "" : ", ") + "\"" + name + "\": " + p->json();
      first = false;
      const auto& s = p->stats();
      log_->info("{}: velocity RMSE {:.4f} m/s, position RMSE {:.4f} m (horizontal {:.4f} m) over {} samples", name,
                 s.velocity.rmse().value_or(0), s.position.rmse().value_or(0), s.horizontal.rmse().value_or(0),
                 s.velocity.count);
      p->close();
    }
    json += "}}\n";
    if (!summary_path_.empty()) imanav::writeFileAtomically(summary_path_, json);
  }

 private:
  bool inWindows(Timestamp t) const {
    if (windows_.empty()) return true;
    for (const auto& w : windows_) {
      if (t >= w.start && t <= w.end) return true;
    }
    return false;
  }

  PipelineMetrics& pipeline(const std::string& name) {
    auto it = pipelines_.find(name);
    if (it == pipelines_.end()) {
      const std::string series = series_dir_.empty() ? std::string() : series_dir_ + "/" + name + ".csv";
      it = pipelines_.emplace(name, std::make_unique<PipelineMetrics>(name, series)).first;
    }
    return *it->second;
  }

  std::shared_ptr<spdlog::logger> log_;
  TruthBuffer truth_;
  bool truth_attitude_ = true;
  bool truth_velocity_ = true;
  Eigen::Vector3d lever_arm_ = Eigen::Vector3d::Zero();
  std::map<std::string, std::unique_ptr<PipelineMetrics>> pipelines_;
  std::string summary_path_;
  std::string series_dir_;
  Timestamp skip_until_ = 0;
  std::vector<nodes::TimeWindow> windows_;
  int truth_port_ = 0;
};

PluginDescriptor describe() {
  PluginDescriptor d;
  d.name = "metrics";
  d.kind = PluginKind::Sink;
  d.version = "1.0.0";
  d.summary = "Errors against truth per pipeline (eq. 29): RMSE, max, final; writes summary.json and error series";
  d.params.real("skip_initial").si("s").def(0.0).in(0, 1e6).help("errors before this time are left out of the statistics");
  nodes::declareTimeWindowParams(d.params, "only score solutions inside these windows, ends included (e.g. GNSS outages)");
  d.params.flag("series").def(true).help("write errors/<pipeline>.csv with the error over time");
  d.params.text("summary").def("summary.json").help("file name of the summary in the output folder");
  d.params.reals("reference_lever_arm").si("m").in(-100, 100)
      .help("the point the truth/reference describes, from the IMU, in reference_body_frame (e.g. the GNSS antenna of an "
            "RTK .pos); the solutions' position is moved there before scoring; unset: the IMU");
  d.params.text("reference_body_frame").def(std::string("rfu")).oneOf({"rfu", "frd"})
      .help("frame of reference_lever_arm: rfu (right, forward, up) or frd (forward, right, down)");
  d.ports = {PortSpec::input("truth", MessageType::Nav, "ground truth at the IMU rate"),
             PortSpec::inputs("nav", MessageType::Nav, "solutions to score; the producer names the pipeline")};
  d.create_node = [] { return std::make_unique<Metrics>(); };
  return d;
}

}  // namespace

}  // namespace imanav::metrics

IMANAV_PLUGIN(imanav::metrics::describe)

// Sink plugin `latency_probe`: in a real-time run (executor realtime: true)
// the wall-clock delay from the instant a source sample stamped t is due
// (imanav::realtimeSchedule) to the arrival here of the solution stamped t,
// i.e. "IMU sample in -> fused solution out". Must run in the process of
// the sources. Writes `file` (JSON): count, p50, p99, max, mean in seconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

#include "imanav/base/atomic_file.hpp"
#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

class LatencyProbe final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    log_ = ctx.log;
    path_ = ctx.output_dir.empty() ? std::string() : ctx.output_dir + "/" + ctx.params.text("file");
    skip_ = ctx.params.real("skip_initial");
    capacity_ = static_cast<std::size_t>(ctx.params.integer("max_samples"));
  }
  void start() override {
    seconds_.clear();
    seconds_.reserve(capacity_);  // no allocation per solution
    without_schedule_ = 0;
    first_ = -1;
  }
  void process(const imanav::Input& in, imanav::Output&) override {
    const auto now = std::chrono::steady_clock::now();
    const auto schedule = imanav::realtimeSchedule();
    if (!schedule) {
      ++without_schedule_;
      return;
    }
    const imanav::Timestamp t = in.time();
    if (first_ < 0) first_ = t;
    if (imanav::toSeconds(t - first_) < skip_ || seconds_.size() >= capacity_) return;
    seconds_.push_back(std::chrono::duration<double>(now - schedule->due(t)).count());
  }
  void finish() override {
    if (seconds_.empty()) {
      log_->warn("no latency measured ({} solutions without a real-time schedule: run with executor.realtime=true, "
                 "in the process of the sources)", without_schedule_);
      return;
    }
    std::vector<double> v = seconds_;
    std::sort(v.begin(), v.end());
    auto quantile = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
    double mean = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    char json[256];
    std::snprintf(json, sizeof json, "{\"count\": %zu, \"p50_s\": %.9g, \"p99_s\": %.9g, \"max_s\": %.9g, \"mean_s\": %.9g}\n",
                  v.size(), quantile(0.5), quantile(0.99), v.back(), mean);
    log_->info("latency over {} solutions: p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us", v.size(), quantile(0.5) * 1e6,
               quantile(0.99) * 1e6, v.back() * 1e6);
    if (!path_.empty()) imanav::writeFileAtomically(path_, json);
  }

 private:
  std::string path_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<double> seconds_;
  std::size_t capacity_ = 1'000'000;
  double skip_ = 1.0;
  imanav::Timestamp first_ = -1;
  std::uint64_t without_schedule_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "latency_probe";
  d.kind = imanav::PluginKind::Sink;
  d.version = "1.0.0";
  d.summary = "Real-time latency from a source sample's due time to the arrival of the solution of that time";
  auto& s = d.params;
  s.text("file").def(std::string("latency.json")).help("JSON written into the run's output folder");
  s.real("skip_initial").si("s").def(1.0).atLeast(0).help("leave out the first seconds of data (start-up)");
  s.integer("max_samples").def(std::int64_t{1'000'000}).in(1, 100'000'000).help("latencies kept (allocated at start)");
  d.ports = {imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions to time")};
  d.create_node = [] { return std::make_unique<LatencyProbe>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

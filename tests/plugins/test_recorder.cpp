// Test sink: writes every NavSolution it gets, bit-exact (hex floats), to
// <out>/<id>.txt, optionally sleeping per message to act as a slow consumer.
#include <chrono>
#include <cstdio>
#include <thread>

#include "imanav/runtime/plugin.hpp"

namespace {

class Recorder final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    path_ = ctx.output_dir.empty() ? std::string() : ctx.output_dir + "/" + ctx.id + ".txt";
    delay_ = ctx.params.real("delay");
  }
  void start() override {
    if (!path_.empty()) file_ = std::fopen(path_.c_str(), "w");
  }
  void process(const imanav::Input& in, imanav::Output&) override {
    const auto& n = in.as<imanav::NavSolution>();
    if (file_) {
      std::fprintf(file_, "%d %d %lld %s %a %a %a\n", in.port, in.channel, static_cast<long long>(n.header.t),
                   n.producer.c_str(), n.vel_enu[0], n.vel_enu[1], n.vel_enu[2]);
    }
    if (delay_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay_));
  }
  void stop() override {
    if (file_) std::fclose(file_);
    file_ = nullptr;
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  double delay_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_recorder";
  d.kind = imanav::PluginKind::Sink;
  d.version = "0.1";
  d.summary = "test sink";
  d.params.real("delay").si("s").def(0.0).in(0, 1).help("sleep per message");
  d.ports = {imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions")};
  d.create_node = [] { return std::make_unique<Recorder>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

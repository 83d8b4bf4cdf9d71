// Source plugin `ros2_imu` (docs/ros2.md, "The sources"): sensor_msgs/Imu
// samples of one or more ROS 2 topics (one per IMU of an array) as the
// imanav IMU samples a file source emits, on imu[k] for the k-th topic:
// rates in the RFU sensor frame (ROS's FLU converted in
// imanav/ros2/sensor_messages.hpp), stamped with the header's data time.
// The topics are merged in timestamp order: the next epoch is emitted once
// every topic still streaming has a sample waiting, so the graph sees what
// a replay of the same data from files shows it. A topic's stream ends when
// its publishers have gone (or after expected_samples, or idle_timeout).
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "imanav/ros2/sensor_messages.hpp"
#include "imanav/ros2/shared_domain.hpp"
#include "imanav/ros2/source_node.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace ros2 = imanav::ros2;
using imanav::Timestamp;

class Ros2Imu final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override {
    node_ = "node '" + ctx.id + "'";
    log_ = ctx.log;
    topics_ = ros2::topicParams(ctx, "topics");
    settings_ = ros2::sourceSettings(ctx);
    imu_port_ = ctx.outputPort("imu");
  }

  int outputChannels(int port) const override {
    return port == imu_port_ ? static_cast<int>(topics_.size()) : -1;
  }

  void start() override {
    domain_ = ros2::sharedDomain();
    streams_.clear();
    streams_.reserve(topics_.size());
    for (std::size_t k = 0; k < topics_.size(); ++k) {
      streams_.push_back(std::make_unique<Stream>(*domain_, topics_[k], settings_, node_));
    }
    epochs_ = 0;
    log_->info("subscribed to sensor_msgs/Imu on {} topic(s), the first {} (DDS domain {}, {} up to {} samples)",
               topics_.size(), topics_.front(), domain_->id(), settings_.qos.describe(), settings_.buffer_samples);
  }

  std::optional<Timestamp> nextTime() override {
    std::optional<Timestamp> t;
    for (std::size_t k = 0; k < streams_.size(); ++k) {
      Stream& s = *streams_[k];
      if (!s.head && !s.ended) fill(s, static_cast<std::uint32_t>(k));
      if (s.head && (!t || s.head->header.t < *t)) t = s.head->header.t;
    }
    return t;
  }

  void emitNext(imanav::Output& out) override {
    const Timestamp t = *nextTime();
    for (std::size_t k = 0; k < streams_.size(); ++k) {
      Stream& s = *streams_[k];
      if (!s.head || s.head->header.t != t) continue;
      s.head->header.seq = epochs_;
      out.emit(imu_port_, imanav::Message(*s.head), static_cast<int>(k));
      s.head.reset();
    }
    ++epochs_;
  }

  void finish() override {
    for (const auto& s : streams_) {
      log_->info("{}: {} samples received", s->sub.topic(), s->sub.taken());
      if (const auto lost = s->sub.rejected()) {
        log_->warn("{}: {} samples lost: the buffer (buffer_samples {}) was full", s->sub.topic(), lost,
                   settings_.buffer_samples);
      }
    }
    log_->info("{} IMU epochs emitted", epochs_);
  }

  void stop() override {
    streams_.clear();
    domain_.reset();
  }

 private:
  struct Stream {
    Stream(imanav::dds::Domain& domain, const std::string& topic, const ros2::SourceSettings& settings,
           const std::string& node)
        : sub(domain.participant(), sensor_msgs_msg_dds__Imu__desc, topic, settings.qos, settings.buffer_samples,
              settings.end),
          order(node, topic, settings.time_origin) {}
    ros2::Subscription sub;
    ros2::StampOrder order;
    std::optional<imanav::ImuSample> head;
    bool ended = false;
  };

  void fill(Stream& s, std::uint32_t k) {
    if (!ros2::waitForSample(s.sub, *log_)) {
      s.ended = true;
      return;
    }
    const auto& msg = *static_cast<const sensor_msgs_msg_dds__Imu_*>(s.sub.sample());
    const Timestamp t = s.order.next(msg.header_.stamp_);
    if (const std::string problem = ros2::imuProblem(msg); !problem.empty()) s.order.fail(msg.header_.stamp_, problem);
    s.head = ros2::fromImu(msg, t, k);
  }

  std::string node_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<std::string> topics_;
  ros2::SourceSettings settings_;
  std::shared_ptr<imanav::dds::Domain> domain_;
  std::vector<std::unique_ptr<Stream>> streams_;
  std::uint64_t epochs_ = 0;
  int imu_port_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ros2_imu";
  d.kind = imanav::PluginKind::Source;
  d.version = "0.1.0";
  d.summary = "Subscribes to ROS 2 sensor_msgs/Imu topics over DDS (one per IMU) and emits their samples in timestamp order (docs/ros2.md)";
  auto& s = d.params;
  s.texts("topics").def(std::vector<std::string>{"/imu/data"})
      .help("ROS 2 topics of sensor_msgs/Imu (DDS topics rt/...), one per IMU: the k-th is imu[k]");
  ros2::declareSourceParams(s, "sensor_data");
  d.ports = {imanav::PortSpec::outputs("imu", imanav::MessageType::Imu,
                                       "IMU k: the k-th topic's samples, rates in the RFU sensor frame")};
  d.create_node = [] { return std::make_unique<Ros2Imu>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

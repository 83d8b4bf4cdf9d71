#include "imanav/ros2/source_node.hpp"

#include <cstdio>
#include <stdexcept>

#include "imanav/base/config_error.hpp"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/ros2/sensor_messages.hpp"
#include "imanav/runtime/executor.hpp"

namespace imanav::ros2 {

namespace {

std::string stampText(const builtin_interfaces_msg_dds__Time_& stamp) {
  char text[48];
  std::snprintf(text, sizeof text, "%d.%09u", stamp.sec_, stamp.nanosec_);
  return text;
}

std::string timeText(Timestamp t) {
  char text[48];
  const Timestamp sec = t / kNanosPerSecond, ns = t % kNanosPerSecond;
  std::snprintf(text, sizeof text, "%s%lld.%09lld", t < 0 ? "-" : "", static_cast<long long>(sec < 0 ? -sec : sec),
                static_cast<long long>(ns < 0 ? -ns : ns));
  return text;
}

}  // namespace

void declareSourceParams(ParamSchema& s, const std::string& default_qos) {
  s.text("qos").def(default_qos).oneOf({"sensor_data", "default"})
      .help("ROS 2 QoS profile of the subscription: sensor_data (best_effort, matches every publisher; samples may be "
            "lost) or default (reliable: nothing lost, matches reliable publishers only; use it for replays)");
  s.text("durability").def(std::string("volatile")).oneOf({"volatile", "transient_local"})
      .help("volatile (ROS 2's profiles): samples published before the subscription has discovered the publisher are "
            "not received; transient_local: they are (a late joiner gets the publisher's history), but only "
            "transient_local publishers match (a replay publisher set so loses nothing at its start)");
  s.real("wait_for_publisher").si("s").def(60.0).in(0, 86400)
      .help("error when no publisher has matched within this time; 0: wait for ever");
  s.real("idle_timeout").si("s").def(0.0).in(0, 86400)
      .help("the stream ends after this long without a sample once a publisher matched (wall clock, for live "
            "publishers that never go away); 0: it ends when every publisher has gone");
  s.integer("expected_samples").def(std::int64_t{0}).in(0, 1'000'000'000'000)
      .help("the stream (of each topic) ends after this many samples; 0: not known");
  s.integer("buffer_samples").def(std::int64_t{100000}).in(16, 100'000'000)
      .help("samples the subscription holds while the pipeline is busy elsewhere (reliable: a full buffer slows the "
            "publisher down; best_effort: samples beyond it are lost and counted)");
  s.real("time_origin_s").si("s").def(0.0)
      .help("the header stamp (s since the ROS epoch) that becomes t = 0; 0: stamps as they are");
}

SourceSettings sourceSettings(const NodeContext& ctx) {
  const auto& p = ctx.params;
  SourceSettings s;
  s.qos = p.text("qos") == "default" ? dds::QosSpec::ros2Default() : dds::QosSpec::ros2SensorData();
  s.qos.history = dds::History::KeepAll;  // the profile's reliability; the history is the reader's own
  if (p.text("durability") == "transient_local") s.qos.durability = dds::Durability::TransientLocal;
  s.end.wait_for_publisher_s = p.real("wait_for_publisher");
  s.end.idle_timeout_s = p.real("idle_timeout");
  s.end.expected_samples = static_cast<std::uint64_t>(p.integer("expected_samples"));
  s.buffer_samples = static_cast<int>(p.integer("buffer_samples"));
  s.time_origin = fromSeconds(p.real("time_origin_s"));
  return s;
}

std::vector<std::string> topicParams(const NodeContext& ctx, const std::string& name) {
  const auto& p = ctx.params;
  const auto spec = p.items().find(name);
  std::vector<std::string> topics;
  if (spec != p.items().end() && std::holds_alternative<std::vector<std::string>>(spec->second.value)) {
    topics = p.texts(name);
  } else {
    topics.push_back(p.text(name));
  }
  if (topics.empty()) {
    throw ConfigError(p.where(name), "node '" + ctx.id + "': " + name + " names no topic", "e.g. [/imu/data]");
  }
  for (const auto& t : topics) {
    try {
      dds::ros2TopicName(t);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(p.where(name), "node '" + ctx.id + "': " + e.what(), "a ROS 2 topic such as /imu/data");
    }
  }
  return topics;
}

bool waitForSample(Subscription& sub, spdlog::logger& log) {
  for (;;) {
    if (stopRequested()) {
      log.info("{}: stop requested after {} samples", sub.topic(), sub.taken());
      return false;
    }
    switch (sub.next(std::chrono::milliseconds(100))) {
      case Subscription::Next::Sample: return true;
      case Subscription::Next::End:
        log.info("{}: stream ended after {} samples: {}", sub.topic(), sub.taken(), sub.endReason());
        return false;
      case Subscription::Next::Waiting: break;
    }
  }
}

Timestamp StampOrder::next(const builtin_interfaces_msg_dds__Time_& stamp) {
  ++count_;
  const Timestamp t = fromRos2Time(stamp) - origin_;
  if (count_ > 1 && t <= last_) {
    fail(stamp, "its time " + timeText(t) + " s is not after the previous sample's " + timeText(last_) +
                    " s (the stream must be in timestamp order)");
  }
  last_ = t;
  return t;
}

void StampOrder::fail(const builtin_interfaces_msg_dds__Time_& stamp, const std::string& problem) const {
  throw std::runtime_error(node_ + ": " + topic_ + " sample " + std::to_string(index()) + " (stamp " +
                           stampText(stamp) + " s): " + problem);
}

}  // namespace imanav::ros2

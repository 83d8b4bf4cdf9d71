#pragma once
// What the ROS 2 source nodes (ros2_imu, ros2_navsatfix; docs/ros2.md "The
// sources") share: their common parameters, waiting for a topic's next
// sample while honouring a stop request, and the data time of a sample
// with the order check that keeps a replay in timestamp order.
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "imanav/dds/qos.hpp"
#include "imanav/ros2/subscription.hpp"
#include "imanav/runtime/node.hpp"
#include "imanav/runtime/params.hpp"
#include "sensor_msgs/msg/Imu_.h"

namespace imanav::ros2 {

// qos (sensor_data | default), durability, wait_for_publisher, idle_timeout,
// expected_samples, buffer_samples, time_origin_s.
void declareSourceParams(ParamSchema& s, const std::string& default_qos);

struct SourceSettings {
  dds::QosSpec qos;
  StreamEnd end;
  int buffer_samples = 0;
  Timestamp time_origin = 0;  // the header stamp that becomes t = 0
};
SourceSettings sourceSettings(const NodeContext& ctx);

// A ROS 2 topic parameter (a string, or each string of a list), checked
// with ros2TopicName: a ConfigError at the parameter for a name ROS 2 refuses.
std::vector<std::string> topicParams(const NodeContext& ctx, const std::string& name);

// Blocks until `sub` has its next sample (true) or its stream ended or a
// stop was requested (false; logged once at info with the reason).
bool waitForSample(Subscription& sub, spdlog::logger& log);

// The data times of one topic: header stamp minus the time origin, each
// after the previous one. Errors name the node, the topic and the index of
// the sample (0 = the first received).
class StampOrder {
 public:
  StampOrder(std::string node, std::string topic, Timestamp origin)
      : node_(std::move(node)), topic_(std::move(topic)), origin_(origin) {}
  // Throws std::runtime_error for a stamp not after the previous one.
  Timestamp next(const builtin_interfaces_msg_dds__Time_& stamp);
  // Throws std::runtime_error "<node>: <topic> sample <i> (stamp <s> s): <problem>".
  [[noreturn]] void fail(const builtin_interfaces_msg_dds__Time_& stamp, const std::string& problem) const;
  std::uint64_t index() const { return count_ == 0 ? 0 : count_ - 1; }  // of the sample last given to next()

 private:
  std::string node_;
  std::string topic_;
  Timestamp origin_ = 0;
  Timestamp last_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace imanav::ros2

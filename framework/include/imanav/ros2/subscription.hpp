#pragma once
// A subscription to one ROS 2 topic for a source node (docs/ros2.md, "The
// sources"): a Cyclone DDS reader of rt/<topic> with a ROS 2 QoS profile's
// reliability, whose samples are taken one at a time, and the rules that
// say when the stream has ended:
//
//   * every matched publisher has gone (after at least one matched) and the
//     reader holds nothing more: the normal end of a replay (a reliable
//     writer deleted after its samples were acknowledged; Cyclone delivers
//     a proxy writer's queued samples before it drops the match);
//   * expected_samples taken (0: not known);
//   * idle_timeout without a sample, once a publisher matched (0: never;
//     wall clock, for live streams whose publisher never goes away).
//
// No publisher within wait_for_publisher (0: wait for ever) is an error.
// The reader keeps every sample not yet taken (keep_all, up to
// buffer_samples, reader-side only: history does not take part in QoS
// matching), so a source may wait on another topic meanwhile: with a
// reliable publisher a full buffer slows the publisher down (flow
// control); with best_effort the samples that find no room are lost and
// counted (rejected()).
#include <chrono>
#include <cstdint>
#include <string>

#include <dds/dds.h>

#include "imanav/dds/qos.hpp"

namespace imanav::ros2 {

struct StreamEnd {
  double wait_for_publisher_s = 60.0;
  double idle_timeout_s = 0.0;
  std::uint64_t expected_samples = 0;
};

class Subscription {
 public:
  enum class Next { Sample, End, Waiting };

  // Throws std::invalid_argument for a topic ROS 2 refuses, DdsError when
  // Cyclone refuses the topic or reader.
  Subscription(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& ros_topic,
               const dds::QosSpec& profile, int buffer_samples, const StreamEnd& end);
  ~Subscription();
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  // Waits at most `slice` for the next sample. Sample: sample() holds it
  // until the next call; End: why in endReason(); Waiting: nothing yet (the
  // caller checks for a stop request and calls again). Throws
  // std::runtime_error naming the topic when no publisher matched within
  // wait_for_publisher.
  Next next(std::chrono::milliseconds slice);
  const void* sample() const { return loan_; }

  std::uint64_t taken() const { return taken_; }  // samples with data so far
  std::uint64_t rejected() const;                // samples the buffer had no room for
  const std::string& topic() const { return ros_topic_; }
  const std::string& ddsTopic() const { return dds_topic_; }
  const std::string& endReason() const { return end_reason_; }

 private:
  bool takeOne();
  void releaseLoan();
  Next end(std::string reason);

  std::string ros_topic_;
  std::string dds_topic_;
  StreamEnd end_;
  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
  dds_entity_t waitset_ = 0;
  dds_entity_t readcond_ = 0;
  void* loan_ = nullptr;
  std::uint64_t taken_ = 0;
  bool matched_once_ = false;
  bool ended_ = false;
  std::string end_reason_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_sample_;
};

}  // namespace imanav::ros2

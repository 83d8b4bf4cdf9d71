// ROS 2's DDS names (topics rt/..., types pkg::msg::dds_::T_) and its QoS
// profiles, as imanav writes them.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "imanav/dds/qos.hpp"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/dds/topic_name.hpp"

using namespace imanav::dds;
using Catch::Matchers::Contains;

namespace {
std::string refusal(const std::string& topic, const std::string& ns = "/") {
  try {
    ros2TopicName(topic, ns);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("ROS 2 topics are rt/ plus the fully qualified name", "[ros2][names]") {
  CHECK(ros2TopicName("/imu/data") == "rt/imu/data");
  CHECK(ros2TopicName("imu/data") == "rt/imu/data");
  CHECK(ros2TopicName("fix", "/gnss") == "rt/gnss/fix");
  CHECK(ros2TopicName("odometry/filtered", "/robot_1/nav") == "rt/robot_1/nav/odometry/filtered");
  CHECK(ros2TopicName("/diagnostics", "/ignored") == "rt/diagnostics");
  CHECK(ros2TopicName("/_private_ok/x9") == "rt/_private_ok/x9");
  CHECK(isValidTopicName(ros2TopicName("/imu/data")));
}

TEST_CASE("names ROS 2 refuses are refused with the rule", "[ros2][names]") {
  CHECK_THAT(refusal(""), Contains("empty"));
  CHECK_THAT(refusal("/"), Contains("'/' alone"));
  CHECK_THAT(refusal("/imu/"), Contains("must not end with '/'"));
  CHECK_THAT(refusal("/imu//data"), Contains("'//'"));
  CHECK_THAT(refusal("/imu__data"), Contains("'__'"));
  CHECK_THAT(refusal("/imu/0data"), Contains("starts with a digit"));
  CHECK_THAT(refusal("/imu-data"), Contains("'-' is not allowed"));
  CHECK_THAT(refusal("~/imu"), Contains("need a ROS node"));
  CHECK_THAT(refusal("/{node}/imu"), Contains("need a ROS node"));
  CHECK_THAT(refusal("imu", "robot"), Contains("namespace 'robot': must start with '/'"));
  CHECK_THAT(refusal("/" + std::string(kMaxTopicNameLength, 'a')), Contains("longer than 256"));
}

TEST_CASE("ROS 2 types map to <package>::msg::dds_::<Type>_", "[ros2][names]") {
  CHECK(ros2DdsTypeName("sensor_msgs/msg/Imu") == "sensor_msgs::msg::dds_::Imu_");
  CHECK(ros2DdsTypeName("diagnostic_msgs/msg/DiagnosticArray") == "diagnostic_msgs::msg::dds_::DiagnosticArray_");
  CHECK_THROWS_WITH(ros2DdsTypeName("sensor_msgs/Imu"), Contains("expected <package>/msg/<Type>"));
  CHECK_THROWS_WITH(ros2DdsTypeName("std_srvs/srv/Empty"), Contains("expected <package>/msg/<Type>"));
  CHECK_THROWS_WITH(ros2DdsTypeName("/sensor_msgs/msg/Imu"), Contains("expected <package>/msg/<Type>"));
}

TEST_CASE("ROS 2's sensor-data and default QoS profiles", "[ros2][qos]") {
  const QosSpec sensor = QosSpec::ros2SensorData();
  CHECK(sensor.reliability == Reliability::BestEffort);
  CHECK(sensor.history == History::KeepLast);
  CHECK(sensor.depth == 5);
  CHECK(sensor.durability == Durability::Volatile);
  CHECK(sensor.deadline_s == 0);
  CHECK(sensor.liveliness_lease_s == 0);
  CHECK(sensor.describe() == "best_effort, keep_last 5, volatile");

  const QosSpec def = QosSpec::ros2Default();
  CHECK(def.reliability == Reliability::Reliable);
  CHECK(def.history == History::KeepLast);
  CHECK(def.depth == 10);
  CHECK(def.durability == Durability::Volatile);
  CHECK(def.describe() == "reliable, keep_last 10, volatile");
}

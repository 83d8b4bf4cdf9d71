#pragma once
// How ROS 2 names its topics and types on DDS (docs/ros2.md), so imanav can
// publish and subscribe where ROS 2 nodes do, without ROS.
//
// Topics: a ROS 2 topic /a/b is the DDS topic "rt/a/b" ("rt" for ROS topic;
// services use rq/ and rr/). A relative name ("imu/data") is taken in the
// namespace given, "/" by default. ROS 2 names are tokens of letters, digits
// and '_' separated by '/'; a token does not start with a digit, no "__",
// no "//", no trailing '/'. Private names (~) and substitutions ({node})
// need a node and are refused here.
//
// Types: sensor_msgs/msg/Imu is the DDS type sensor_msgs::msg::dds_::Imu_
// (rosidl_generator_dds_idl's mapping, used by rmw_cyclonedds_cpp and
// rmw_fastrtps_cpp).
#include <string>
#include <string_view>

namespace imanav::dds {

inline constexpr std::string_view kRos2TopicPrefix = "rt";

// "/imu/data" or ("imu/data", "/") -> "rt/imu/data"; ("data", "/imu") ->
// "rt/imu/data". Throws std::invalid_argument naming the rule broken, when
// the topic or the namespace is not a valid ROS 2 name or the DDS topic
// would be longer than kMaxTopicNameLength.
std::string ros2TopicName(std::string_view ros_topic, std::string_view ros_namespace = "/");

// "sensor_msgs/msg/Imu" -> "sensor_msgs::msg::dds_::Imu_". Throws
// std::invalid_argument unless the name is <package>/msg/<Type>.
std::string ros2DdsTypeName(std::string_view ros_type);

}  // namespace imanav::dds

#pragma once
// The ROS 2 message types compiled by idlc from framework/idl/ros2
// (docs/ros2.md): for each, its ROS name, the Cyclone DDS descriptor of its
// generated C struct (sensor_msgs_msg_dds__Imu_ in "sensor_msgs/msg/Imu_.h")
// and that struct's size. The DDS type name, descriptor->m_typename, is
// ros2DdsTypeName(ros_name).
#include <cstddef>
#include <span>
#include <string_view>

#include <dds/dds.h>

namespace imanav::ros2 {

struct MessageType {
  std::string_view ros_name;                 // "sensor_msgs/msg/Imu"
  const dds_topic_descriptor_t* descriptor;  // for dds_create_topic
  std::size_t sample_size;                   // sizeof the generated C struct
};

// Every compiled type, the nested ones (builtin_interfaces/msg/Time,
// std_msgs/msg/Header, geometry_msgs/msg/Vector3, ...) included.
std::span<const MessageType> messageTypes();

// The type named `ros_name`, or nullptr.
const MessageType* findMessageType(std::string_view ros_name);

}  // namespace imanav::ros2

#include "imanav/ros2/message_types.hpp"

#include <algorithm>

#include "builtin_interfaces/msg/Time_.h"
#include "diagnostic_msgs/msg/DiagnosticArray_.h"
#include "diagnostic_msgs/msg/DiagnosticStatus_.h"
#include "diagnostic_msgs/msg/KeyValue_.h"
#include "geometry_msgs/msg/Point_.h"
#include "geometry_msgs/msg/Pose_.h"
#include "geometry_msgs/msg/PoseWithCovariance_.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped_.h"
#include "geometry_msgs/msg/Quaternion_.h"
#include "geometry_msgs/msg/Twist_.h"
#include "geometry_msgs/msg/TwistWithCovariance_.h"
#include "geometry_msgs/msg/TwistWithCovarianceStamped_.h"
#include "geometry_msgs/msg/Vector3_.h"
#include "nav_msgs/msg/Odometry_.h"
#include "sensor_msgs/msg/Imu_.h"
#include "sensor_msgs/msg/NavSatFix_.h"
#include "sensor_msgs/msg/NavSatStatus_.h"
#include "std_msgs/msg/Header_.h"

namespace imanav::ros2 {

namespace {
const MessageType kTypes[] = {
    {"builtin_interfaces/msg/Time", &builtin_interfaces_msg_dds__Time__desc,
     sizeof(builtin_interfaces_msg_dds__Time_)},
    {"diagnostic_msgs/msg/DiagnosticArray", &diagnostic_msgs_msg_dds__DiagnosticArray__desc,
     sizeof(diagnostic_msgs_msg_dds__DiagnosticArray_)},
    {"diagnostic_msgs/msg/DiagnosticStatus", &diagnostic_msgs_msg_dds__DiagnosticStatus__desc,
     sizeof(diagnostic_msgs_msg_dds__DiagnosticStatus_)},
    {"diagnostic_msgs/msg/KeyValue", &diagnostic_msgs_msg_dds__KeyValue__desc,
     sizeof(diagnostic_msgs_msg_dds__KeyValue_)},
    {"geometry_msgs/msg/Point", &geometry_msgs_msg_dds__Point__desc,
     sizeof(geometry_msgs_msg_dds__Point_)},
    {"geometry_msgs/msg/Pose", &geometry_msgs_msg_dds__Pose__desc,
     sizeof(geometry_msgs_msg_dds__Pose_)},
    {"geometry_msgs/msg/PoseWithCovariance", &geometry_msgs_msg_dds__PoseWithCovariance__desc,
     sizeof(geometry_msgs_msg_dds__PoseWithCovariance_)},
    {"geometry_msgs/msg/PoseWithCovarianceStamped", &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc,
     sizeof(geometry_msgs_msg_dds__PoseWithCovarianceStamped_)},
    {"geometry_msgs/msg/Quaternion", &geometry_msgs_msg_dds__Quaternion__desc,
     sizeof(geometry_msgs_msg_dds__Quaternion_)},
    {"geometry_msgs/msg/Twist", &geometry_msgs_msg_dds__Twist__desc,
     sizeof(geometry_msgs_msg_dds__Twist_)},
    {"geometry_msgs/msg/TwistWithCovariance", &geometry_msgs_msg_dds__TwistWithCovariance__desc,
     sizeof(geometry_msgs_msg_dds__TwistWithCovariance_)},
    {"geometry_msgs/msg/TwistWithCovarianceStamped", &geometry_msgs_msg_dds__TwistWithCovarianceStamped__desc,
     sizeof(geometry_msgs_msg_dds__TwistWithCovarianceStamped_)},
    {"geometry_msgs/msg/Vector3", &geometry_msgs_msg_dds__Vector3__desc,
     sizeof(geometry_msgs_msg_dds__Vector3_)},
    {"nav_msgs/msg/Odometry", &nav_msgs_msg_dds__Odometry__desc,
     sizeof(nav_msgs_msg_dds__Odometry_)},
    {"sensor_msgs/msg/Imu", &sensor_msgs_msg_dds__Imu__desc,
     sizeof(sensor_msgs_msg_dds__Imu_)},
    {"sensor_msgs/msg/NavSatFix", &sensor_msgs_msg_dds__NavSatFix__desc,
     sizeof(sensor_msgs_msg_dds__NavSatFix_)},
    {"sensor_msgs/msg/NavSatStatus", &sensor_msgs_msg_dds__NavSatStatus__desc,
     sizeof(sensor_msgs_msg_dds__NavSatStatus_)},
    {"std_msgs/msg/Header", &std_msgs_msg_dds__Header__desc,
     sizeof(std_msgs_msg_dds__Header_)},
};
}  // namespace

std::span<const MessageType> messageTypes() { return kTypes; }

const MessageType* findMessageType(std::string_view ros_name) {
  const auto it = std::find_if(std::begin(kTypes), std::end(kTypes),
                               [&](const MessageType& t) { return t.ros_name == ros_name; });
  return it == std::end(kTypes) ? nullptr : &*it;
}

}  // namespace imanav::ros2

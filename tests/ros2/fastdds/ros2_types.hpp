#pragma once
// The ROS 2 messages the Fast DDS peer exchanges with imanav, hand-written
// over Fast CDR as Fast DDS 2.9 TopicDataTypes (no fastddsgen): plain C++
// structs whose fields follow ROS 2's rosidl definitions in order, and the
// DDS type names rosidl_generator_dds_idl gives them
// (sensor_msgs::msg::dds_::Imu_, ...). Plain CDR (XCDR1), little endian,
// as rmw_fastrtps_cpp and rmw_cyclonedds_cpp send them.
#include <array>
#include <cstdint>
#include <string>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace imanav_fastdds {

struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
struct Header {
  Time stamp;
  std::string frame_id;
};
struct Vector3 {
  double x = 0, y = 0, z = 0;
};
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};

// sensor_msgs/msg/Imu
struct Imu {
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};

// sensor_msgs/msg/NavSatFix (NavSatStatus inlined: int8 status, uint16 service)
struct NavSatFix {
  Header header;
  std::int8_t status = 0;
  std::uint16_t service = 0;
  double latitude = 0, longitude = 0, altitude = 0;
  std::array<double, 9> position_covariance{};
  std::uint8_t position_covariance_type = 0;
};

// nav_msgs/msg/Odometry
struct Odometry {
  Header header;
  std::string child_frame_id;
  Vector3 position;  // geometry_msgs/Point
  Quaternion orientation;
  std::array<double, 36> pose_covariance{};
  Vector3 linear, angular;  // geometry_msgs/Twist
  std::array<double, 36> twist_covariance{};
};

// One TopicDataType for each: Msg has serialize/deserialize functions in
// ros2_types.cpp.
template <class Msg>
class Ros2Type final : public eprosima::fastdds::dds::TopicDataType {
 public:
  Ros2Type();
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override { return new Msg(); }
  void deleteData(void* data) override { delete static_cast<Msg*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }  // keyless
};

using ImuType = Ros2Type<Imu>;
using NavSatFixType = Ros2Type<NavSatFix>;
using OdometryType = Ros2Type<Odometry>;

}  // namespace imanav_fastdds

// The ROS 2 message types compiled from framework/idl/ros2 serialise as the
// ROS 2 message definitions say (ros2/common_interfaces, rosidl's DDS
// mapping): Cyclone DDS's own serializer writes a sample with a distinct
// value in every field, and its bytes must equal plain CDR (XCDR1, little
// endian, as ROS 2 sends) written here field by field from the .msg
// definitions, with each field at its offset; the sample reads back equal.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <dds/ddsi/ddsi_cdrstream.h>

#include "builtin_interfaces/msg/Time_.h"
#include "diagnostic_msgs/msg/DiagnosticArray_.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped_.h"
#include "geometry_msgs/msg/TwistWithCovarianceStamped_.h"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/ros2/message_types.hpp"
#include "nav_msgs/msg/Odometry_.h"
#include "sensor_msgs/msg/Imu_.h"
#include "sensor_msgs/msg/NavSatFix_.h"

using namespace imanav;

namespace {

constexpr std::uint32_t kXcdr1 = 1;

// Plain CDR as the message definitions give it: each primitive aligned to
// its size (at most 8) from the start of the payload; a string is its
// length with the terminating NUL (uint32), its bytes and the NUL; a
// sequence its element count (uint32), then the elements.
class Cdr {
 public:
  std::vector<unsigned char> bytes;

  Cdr& u8(std::uint8_t v) { return put(&v, 1); }
  Cdr& u16(std::uint16_t v) { return put(&v, 2); }
  Cdr& i32(std::int32_t v) { return put(&v, 4); }
  Cdr& u32(std::uint32_t v) { return put(&v, 4); }
  Cdr& f64(double v) { return put(&v, 8); }
  Cdr& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    bytes.insert(bytes.end(), s.begin(), s.end());
    bytes.push_back(0);
    return *this;
  }
  Cdr& f64s(const double* v, int n) {
    for (int i = 0; i < n; ++i) f64(v[i]);
    return *this;
  }
  // Offset the next field of `size` bytes will start at.
  std::size_t next(std::size_t size) const { return (bytes.size() + size - 1) / size * size; }

 private:
  Cdr& put(const void* v, std::size_t size) {
    bytes.resize(next(size), 0);
    const auto* p = static_cast<const unsigned char*>(v);
    bytes.insert(bytes.end(), p, p + size);  // this machine is little endian, as the stream
    return *this;
  }
};

// Cyclone DDS's serialisation of `sample` with the type's descriptor.
std::vector<unsigned char> cycloneCdr(const dds_topic_descriptor_t& desc, const void* sample) {
  dds_ostreamLE_t os;
  dds_ostreamLE_init(&os, 0, kXcdr1);
  dds_stream_writeLE(&os, static_cast<const char*>(sample), desc.m_ops);
  std::vector<unsigned char> out(os.x.m_buffer, os.x.m_buffer + os.x.m_index);
  dds_ostreamLE_fini(&os);
  return out;
}

// Reads `bytes` back into a fresh sample of `T` (free with dds_sample_free).
template <class T>
T cycloneRead(const dds_topic_descriptor_t& desc, const std::vector<unsigned char>& bytes) {
  T out;
  std::memset(&out, 0, sizeof out);
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(bytes.size()), bytes.data(), kXcdr1);
  dds_stream_read(&is, reinterpret_cast<char*>(&out), desc.m_ops);
  dds_istream_fini(&is);
  return out;
}

// Distinct values: field k of a sample gets value(k).
double value(int k) { return 0.5 + k * 1.25; }

void fillDoubles(double* v, int n, int& k) {
  for (int i = 0; i < n; ++i) v[i] = value(k++);
}

struct HeaderValues {
  std::int32_t sec = -1'700'000'123;  // negative on purpose: sec is signed
  std::uint32_t nanosec = 999'999'999;
  std::string frame_id;
};

void fill(std_msgs_msg_dds__Header_& h, const HeaderValues& v) {
  h.stamp_.sec_ = v.sec;
  h.stamp_.nanosec_ = v.nanosec;
  h.frame_id_ = const_cast<char*>(v.frame_id.c_str());
}

// std_msgs/Header: builtin_interfaces/Time stamp (int32 sec, uint32 nanosec), string frame_id.
void expect(Cdr& c, const HeaderValues& v) { c.i32(v.sec).u32(v.nanosec).str(v.frame_id); }

bool sameDoubles(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

const dds_topic_descriptor_t& descriptorOf(const char* ros_name) {
  const ros2::MessageType* t = ros2::findMessageType(ros_name);
  REQUIRE(t != nullptr);
  return *t->descriptor;
}

}  // namespace

TEST_CASE("every ROS 2 type has rosidl's DDS type name", "[ros2][types]") {
  REQUIRE(ros2::messageTypes().size() == 18);
  for (const ros2::MessageType& t : ros2::messageTypes()) {
    INFO(t.ros_name);
    CHECK(std::string(t.descriptor->m_typename) == dds::ros2DdsTypeName(t.ros_name));
    CHECK(t.descriptor->m_nkeys == 0);  // ROS 2 messages have no keys
  }
  CHECK(std::string(descriptorOf("sensor_msgs/msg/Imu").m_typename) == "sensor_msgs::msg::dds_::Imu_");
  CHECK(std::string(descriptorOf("sensor_msgs/msg/NavSatFix").m_typename) == "sensor_msgs::msg::dds_::NavSatFix_");
  CHECK(std::string(descriptorOf("nav_msgs/msg/Odometry").m_typename) == "nav_msgs::msg::dds_::Odometry_");
  CHECK(std::string(descriptorOf("geometry_msgs/msg/PoseWithCovarianceStamped").m_typename) ==
        "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_");
  CHECK(std::string(descriptorOf("geometry_msgs/msg/TwistWithCovarianceStamped").m_typename) ==
        "geometry_msgs::msg::dds_::TwistWithCovarianceStamped_");
  CHECK(std::string(descriptorOf("diagnostic_msgs/msg/DiagnosticArray").m_typename) ==
        "diagnostic_msgs::msg::dds_::DiagnosticArray_");
  CHECK(ros2::findMessageType("sensor_msgs/msg/Nope") == nullptr);
}

TEST_CASE("sensor_msgs/Imu serialises as its message definition", "[ros2][types]") {
  const HeaderValues hv{-5, 7, "imu_link"};
  sensor_msgs_msg_dds__Imu_ m{};
  fill(m.header_, hv);
  int k = 0;
  m.orientation_ = {value(k), value(k + 1), value(k + 2), value(k + 3)};
  k += 4;
  fillDoubles(m.orientation_covariance_, 9, k);
  m.angular_velocity_ = {value(k), value(k + 1), value(k + 2)};
  k += 3;
  fillDoubles(m.angular_velocity_covariance_, 9, k);
  m.linear_acceleration_ = {value(k), value(k + 1), value(k + 2)};
  k += 3;
  fillDoubles(m.linear_acceleration_covariance_, 9, k);

  // Header header; Quaternion orientation (x, y, z, w); float64[9]
  // orientation_covariance; Vector3 angular_velocity; float64[9] ...;
  // Vector3 linear_acceleration; float64[9] ...
  Cdr c;
  expect(c, hv);
  const std::size_t orientation_at = c.next(8);
  c.f64(m.orientation_.x_).f64(m.orientation_.y_).f64(m.orientation_.z_).f64(m.orientation_.w_);
  c.f64s(m.orientation_covariance_, 9);
  c.f64(m.angular_velocity_.x_).f64(m.angular_velocity_.y_).f64(m.angular_velocity_.z_);
  c.f64s(m.angular_velocity_covariance_, 9);
  c.f64(m.linear_acceleration_.x_).f64(m.linear_acceleration_.y_).f64(m.linear_acceleration_.z_);
  c.f64s(m.linear_acceleration_covariance_, 9);

  const auto& desc = descriptorOf("sensor_msgs/msg/Imu");
  const auto bytes = cycloneCdr(desc, &m);
  // 8 stamp + 4 + 9 "imu_link\0" = 21, padded to 24, then 37 doubles.
  CHECK(orientation_at == 24);
  CHECK(c.bytes.size() == 24 + 37 * 8);
  CHECK(bytes == c.bytes);

  auto back = cycloneRead<sensor_msgs_msg_dds__Imu_>(desc, bytes);
  CHECK(back.header_.stamp_.sec_ == -5);
  CHECK(back.header_.stamp_.nanosec_ == 7);
  CHECK(std::string(back.header_.frame_id_) == "imu_link");
  CHECK(back.orientation_.w_ == m.orientation_.w_);
  CHECK(back.linear_acceleration_.z_ == m.linear_acceleration_.z_);
  CHECK(sameDoubles(back.angular_velocity_covariance_, m.angular_velocity_covariance_, 9));
  dds_sample_free(&back, &desc, DDS_FREE_CONTENTS);
}

TEST_CASE("sensor_msgs/NavSatFix serialises as its message definition", "[ros2][types]") {
  const HeaderValues hv{1'700'000'000, 123'456'789, "gnss"};
  sensor_msgs_msg_dds__NavSatFix_ m{};
  fill(m.header_, hv);
  m.status_.status_ = sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_NO_FIX_;
  m.status_.service_ = sensor_msgs_msg_dds__NavSatStatus_Constants_SERVICE_GPS_ |
                       sensor_msgs_msg_dds__NavSatStatus_Constants_SERVICE_GALILEO_;
  int k = 0;
  m.latitude_ = value(k++);
  m.longitude_ = value(k++);
  m.altitude_ = value(k++);
  fillDoubles(m.position_covariance_, 9, k);
  m.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_DIAGONAL_KNOWN_;

  // Header header; NavSatStatus status (int8 status, uint16 service);
  // float64 latitude, longitude, altitude; float64[9] position_covariance;
  // uint8 position_covariance_type.
  Cdr c;
  expect(c, hv);
  const std::size_t status_at = c.next(1);
  c.u8(0xFF);  // int8 -1 (STATUS_NO_FIX)
  const std::size_t service_at = c.next(2);
  c.u16(1 | 8);
  const std::size_t latitude_at = c.next(8);
  c.f64(m.latitude_).f64(m.longitude_).f64(m.altitude_).f64s(m.position_covariance_, 9);
  const std::size_t type_at = c.next(1);
  c.u8(2);

  const auto& desc = descriptorOf("sensor_msgs/msg/NavSatFix");
  const auto bytes = cycloneCdr(desc, &m);
  // 8 + 4 + 5 "gnss\0" = 17: status at 17, service at 18, latitude at 24.
  CHECK(status_at == 17);
  CHECK(service_at == 18);
  CHECK(latitude_at == 24);
  CHECK(type_at == 24 + 12 * 8);
  CHECK(c.bytes.size() == 24 + 12 * 8 + 1);
  CHECK(bytes == c.bytes);

  auto back = cycloneRead<sensor_msgs_msg_dds__NavSatFix_>(desc, bytes);
  CHECK(static_cast<std::int8_t>(back.status_.status_) == -1);
  CHECK(back.status_.service_ == 9);
  CHECK(back.altitude_ == m.altitude_);
  CHECK(back.position_covariance_type_ == 2);
  CHECK(sameDoubles(back.position_covariance_, m.position_covariance_, 9));
  dds_sample_free(&back, &desc, DDS_FREE_CONTENTS);
}

namespace {

// Pose (Point position; Quaternion orientation) + float64[36] covariance.
void fillPose(geometry_msgs_msg_dds__PoseWithCovariance_& p, int& k) {
  p.pose_.position_ = {value(k), value(k + 1), value(k + 2)};
  p.pose_.orientation_ = {value(k + 3), value(k + 4), value(k + 5), value(k + 6)};
  k += 7;
  fillDoubles(p.covariance_, 36, k);
}
void expectPose(Cdr& c, const geometry_msgs_msg_dds__PoseWithCovariance_& p) {
  const auto& q = p.pose_.orientation_;
  c.f64(p.pose_.position_.x_).f64(p.pose_.position_.y_).f64(p.pose_.position_.z_);
  c.f64(q.x_).f64(q.y_).f64(q.z_).f64(q.w_).f64s(p.covariance_, 36);
}

// Twist (Vector3 linear; Vector3 angular) + float64[36] covariance.
void fillTwist(geometry_msgs_msg_dds__TwistWithCovariance_& t, int& k) {
  t.twist_.linear_ = {value(k), value(k + 1), value(k + 2)};
  t.twist_.angular_ = {value(k + 3), value(k + 4), value(k + 5)};
  k += 6;
  fillDoubles(t.covariance_, 36, k);
}
void expectTwist(Cdr& c, const geometry_msgs_msg_dds__TwistWithCovariance_& t) {
  c.f64(t.twist_.linear_.x_).f64(t.twist_.linear_.y_).f64(t.twist_.linear_.z_);
  c.f64(t.twist_.angular_.x_).f64(t.twist_.angular_.y_).f64(t.twist_.angular_.z_).f64s(t.covariance_, 36);
}

}  // namespace

TEST_CASE("nav_msgs/Odometry serialises as its message definition", "[ros2][types]") {
  const HeaderValues hv{42, 500'000'000, "map"};
  const std::string child = "base_link";
  nav_msgs_msg_dds__Odometry_ m{};
  fill(m.header_, hv);
  m.child_frame_id_ = const_cast<char*>(child.c_str());
  int k = 0;
  fillPose(m.pose_, k);
  fillTwist(m.twist_, k);

  // Header header; string child_frame_id; PoseWithCovariance pose; TwistWithCovariance twist.
  Cdr c;
  expect(c, hv);
  const std::size_t child_at = c.next(4);
  c.str(child);
  const std::size_t pose_at = c.next(8);
  expectPose(c, m.pose_);
  const std::size_t twist_at = c.next(8);
  expectTwist(c, m.twist_);

  const auto& desc = descriptorOf("nav_msgs/msg/Odometry");
  const auto bytes = cycloneCdr(desc, &m);
  // 8 + 4 + 4 "map\0" = 16; child 4 + 10 = 30, padded to 32; pose 43 doubles; twist 42.
  CHECK(child_at == 16);
  CHECK(pose_at == 32);
  CHECK(twist_at == 32 + 43 * 8);
  CHECK(c.bytes.size() == 32 + 85 * 8);
  CHECK(bytes == c.bytes);

  auto back = cycloneRead<nav_msgs_msg_dds__Odometry_>(desc, bytes);
  CHECK(std::string(back.header_.frame_id_) == "map");
  CHECK(std::string(back.child_frame_id_) == "base_link");
  CHECK(sameDoubles(back.pose_.covariance_, m.pose_.covariance_, 36));
  CHECK(sameDoubles(back.twist_.covariance_, m.twist_.covariance_, 36));
  CHECK(back.twist_.twist_.angular_.z_ == m.twist_.twist_.angular_.z_);
  dds_sample_free(&back, &desc, DDS_FREE_CONTENTS);
}

TEST_CASE("geometry_msgs/Pose- and TwistWithCovarianceStamped serialise as their definitions", "[ros2][types]") {
  const HeaderValues hv{3, 4, "odom"};
  int k = 0;

  geometry_msgs_msg_dds__PoseWithCovarianceStamped_ pose{};
  fill(pose.header_, hv);
  fillPose(pose.pose_, k);
  Cdr cp;
  expect(cp, hv);
  expectPose(cp, pose.pose_);
  const auto& pose_desc = descriptorOf("geometry_msgs/msg/PoseWithCovarianceStamped");
  CHECK(cp.bytes.size() == 8 + 4 + 5 + 7 + 43 * 8);  // "odom\0" ends at 17, the pose starts at 24
  CHECK(cycloneCdr(pose_desc, &pose) == cp.bytes);

  geometry_msgs_msg_dds__TwistWithCovarianceStamped_ twist{};
  fill(twist.header_, hv);
  fillTwist(twist.twist_, k);
  Cdr ct;
  expect(ct, hv);
  expectTwist(ct, twist.twist_);
  const auto& twist_desc = descriptorOf("geometry_msgs/msg/TwistWithCovarianceStamped");
  CHECK(ct.bytes.size() == 24 + 42 * 8);
  const auto bytes = cycloneCdr(twist_desc, &twist);
  CHECK(bytes == ct.bytes);
  auto back = cycloneRead<geometry_msgs_msg_dds__TwistWithCovarianceStamped_>(twist_desc, bytes);
  CHECK(sameDoubles(back.twist_.covariance_, twist.twist_.covariance_, 36));
  dds_sample_free(&back, &twist_desc, DDS_FREE_CONTENTS);
}

TEST_CASE("diagnostic_msgs/DiagnosticArray serialises as its message definition", "[ros2][types]") {
  const HeaderValues hv{10, 20, ""};
  // Two statuses, the second with two key/values: sequences of structs with strings.
  diagnostic_msgs_msg_dds__KeyValue_ kv[2] = {{const_cast<char*>("imu"), const_cast<char*>("3")},
                                              {const_cast<char*>("reason"), const_cast<char*>("innovation")}};
  diagnostic_msgs_msg_dds__DiagnosticStatus_ status[2] = {};
  status[0].level_ = diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_OK_;
  status[0].name_ = const_cast<char*>("imanav/ins");
  status[0].message_ = const_cast<char*>("ok");
  status[0].hardware_id_ = const_cast<char*>("");
  status[1].level_ = diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_WARN_;
  status[1].name_ = const_cast<char*>("imanav/fusion");
  status[1].message_ = const_cast<char*>("IMU excluded");
  status[1].hardware_id_ = const_cast<char*>("ima");
  status[1].values_._length = status[1].values_._maximum = 2;
  status[1].values_._buffer = kv;
  diagnostic_msgs_msg_dds__DiagnosticArray_ m{};
  fill(m.header_, hv);
  m.status_._length = m.status_._maximum = 2;
  m.status_._buffer = status;

  // Header header; DiagnosticStatus[] status, each: byte level; string
  // name, message, hardware_id; KeyValue[] values (string key, value).
  Cdr c;
  expect(c, hv);
  const std::size_t count_at = c.next(4);
  c.u32(2);
  c.u8(0).str("imanav/ins").str("ok").str("").u32(0);
  c.u8(1).str("imanav/fusion").str("IMU excluded").str("ima").u32(2);
  c.str("imu").str("3").str("reason").str("innovation");

  const auto& desc = descriptorOf("diagnostic_msgs/msg/DiagnosticArray");
  const auto bytes = cycloneCdr(desc, &m);
  CHECK(count_at == 16);  // 8 + 4 + 1 "\0" = 13, padded to 16
  CHECK(bytes == c.bytes);

  auto back = cycloneRead<diagnostic_msgs_msg_dds__DiagnosticArray_>(desc, bytes);
  REQUIRE(back.status_._length == 2);
  CHECK(back.status_._buffer[1].level_ == 1);
  CHECK(std::string(back.status_._buffer[1].message_) == "IMU excluded");
  REQUIRE(back.status_._buffer[1].values_._length == 2);
  CHECK(std::string(back.status_._buffer[1].values_._buffer[1].value_) == "innovation");
  dds_sample_free(&back, &desc, DDS_FREE_CONTENTS);
}

TEST_CASE("builtin_interfaces/Time is int32 sec then uint32 nanosec", "[ros2][types]") {
  builtin_interfaces_msg_dds__Time_ t{-2, 4'000'000'000u};
  Cdr c;
  c.i32(-2).u32(4'000'000'000u);
  CHECK(c.bytes.size() == 8);
  CHECK(cycloneCdr(descriptorOf("builtin_interfaces/msg/Time"), &t) == c.bytes);
}

#include "ros2_types.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

namespace imanav_fastdds {

namespace {

using eprosima::fastcdr::Cdr;

// Frame ids longer than this are refused (the payload is sized for it).
constexpr std::size_t kMaxString = 255;

void put(Cdr& c, const Header& h) {
  if (h.frame_id.size() > kMaxString) throw std::length_error("frame_id longer than 255 characters");
  c << h.stamp.sec << h.stamp.nanosec << h.frame_id;
}
void get(Cdr& c, Header& h) { c >> h.stamp.sec >> h.stamp.nanosec >> h.frame_id; }
void put(Cdr& c, const Vector3& v) { c << v.x << v.y << v.z; }
void get(Cdr& c, Vector3& v) { c >> v.x >> v.y >> v.z; }
void put(Cdr& c, const Quaternion& q) { c << q.x << q.y << q.z << q.w; }
void get(Cdr& c, Quaternion& q) { c >> q.x >> q.y >> q.z >> q.w; }
template <std::size_t N>
void put(Cdr& c, const std::array<double, N>& a) { c.serializeArray(a.data(), N); }
template <std::size_t N>
void get(Cdr& c, std::array<double, N>& a) { c.deserializeArray(a.data(), N); }

// The fields of each message in rosidl order.
void put(Cdr& c, const Imu& m) {
  put(c, m.header);
  put(c, m.orientation);
  put(c, m.orientation_covariance);
  put(c, m.angular_velocity);
  put(c, m.angular_velocity_covariance);
  put(c, m.linear_acceleration);
  put(c, m.linear_acceleration_covariance);
}
void get(Cdr& c, Imu& m) {
  get(c, m.header);
  get(c, m.orientation);
  get(c, m.orientation_covariance);
  get(c, m.angular_velocity);
  get(c, m.angular_velocity_covariance);
  get(c, m.linear_acceleration);
  get(c, m.linear_acceleration_covariance);
}
void put(Cdr& c, const NavSatFix& m) {
  put(c, m.header);
  c << m.status << m.service << m.latitude << m.longitude << m.altitude;
  put(c, m.position_covariance);
  c << m.position_covariance_type;
}
void get(Cdr& c, NavSatFix& m) {
  get(c, m.header);
  c >> m.status >> m.service >> m.latitude >> m.longitude >> m.altitude;
  get(c, m.position_covariance);
  c >> m.position_covariance_type;
}
void put(Cdr& c, const Odometry& m) {
  put(c, m.header);
  if (m.child_frame_id.size() > kMaxString) throw std::length_error("child_frame_id longer than 255 characters");
  c << m.child_frame_id;
  put(c, m.position);
  put(c, m.orientation);
  put(c, m.pose_covariance);
  put(c, m.linear);
  put(c, m.angular);
  put(c, m.twist_covariance);
}
void get(Cdr& c, Odometry& m) {
  get(c, m.header);
  c >> m.child_frame_id;
  get(c, m.position);
  get(c, m.orientation);
  get(c, m.pose_covariance);
  get(c, m.linear);
  get(c, m.angular);
  get(c, m.twist_covariance);
}

template <class Msg> const char* typeName();
template <> const char* typeName<Imu>() { return "sensor_msgs::msg::dds_::Imu_"; }
template <> const char* typeName<NavSatFix>() { return "sensor_msgs::msg::dds_::NavSatFix_"; }
template <> const char* typeName<Odometry>() { return "nav_msgs::msg::dds_::Odometry_"; }

// An upper bound of the serialized size: encapsulation, the fixed fields
// (at most 75 doubles, Odometry) with alignment, two strings of kMaxString.
constexpr std::uint32_t kMaxPayload = 4 + 8 + 75 * 8 + 8 + 2 * (4 + kMaxString + 1 + 8) + 64;

}  // namespace

template <class Msg>
Ros2Type<Msg>::Ros2Type() {
  setName(typeName<Msg>());
  m_typeSize = kMaxPayload;
  m_isGetKeyDefined = false;
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

template <class Msg>
bool Ros2Type<Msg>::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
  Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  payload->encapsulation = cdr.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
  try {
    cdr.serialize_encapsulation();
    put(cdr, *static_cast<const Msg*>(data));
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  } catch (const std::length_error&) {
    return false;
  }
  payload->length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
  return true;
}

template <class Msg>
bool Ros2Type<Msg>::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
  Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    payload->encapsulation = cdr.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    get(cdr, *static_cast<Msg*>(data));
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  return true;
}

template <class Msg>
std::function<std::uint32_t()> Ros2Type<Msg>::getSerializedSizeProvider(void*) {
  return [] { return kMaxPayload; };
}

template class Ros2Type<Imu>;
template class Ros2Type<NavSatFix>;
template class Ros2Type<Odometry>;

}  // namespace imanav_fastdds

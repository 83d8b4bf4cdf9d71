#pragma once
// The typed, timestamped messages that flow between nodes. Every message is a
// fixed-size value type (fixed Eigen matrices, inline strings) so that the
// in-process queues and the DDS transport carry it without node code knowing
// which, and so that passing one never allocates. Units are SI throughout.
#include <cstdint>
#include <string_view>
#include <variant>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/runtime/fixed_string.hpp"
#include "imanav/time.hpp"

namespace imanav {

inline constexpr int kMaxErrorStates = 15;

struct MessageHeader {
  Timestamp t = 0;         // ns; the instant the content refers to
  std::uint64_t seq = 0;   // per-stream sequence number set by the producer
};

using ProducerName = FixedString<48>;

// One IMU sample: mean specific force and angular rate over (t - dt, t],
// in the IMU's sensor frame.
struct ImuSample {
  MessageHeader header;
  std::uint32_t imu_index = 0;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero();    // rad/s
};

struct GnssFix {
  MessageHeader header;
  Eigen::Vector3d llh = Eigen::Vector3d::Zero();          // lat rad, lon rad, height m
  Eigen::Vector3d vel_enu = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d pos_std_enu = Eigen::Vector3d::Zero();  // m, 1 sigma E N U
  Eigen::Vector3d vel_std_enu = Eigen::Vector3d::Zero();  // m/s, 1 sigma E N U
  bool valid = true;
  bool has_velocity = true;
};

// Bits of NavSolution::flags.
enum NavFlags : std::uint32_t {
  kNavHasAttitude = 1u << 0,
  kNavHasCovariance = 1u << 1,
  kNavDegraded = 1u << 2,      // produced with fewer inputs than configured
  kNavGnssAided = 1u << 3,     // a GNSS fix entered this solution
  kNavGnssRejected = 1u << 4,  // a GNSS fix was gated out at this epoch
  kNavTruth = 1u << 5,         // ground truth, not an estimate
  kNavOffsetUpdated = 1u << 6, // layer 2: second output of an epoch, after eq. (21) took a fix
  kNavReferenceSwitched = 1u << 7, // layer 1's reference IMU changed (imus_mask: the new one)
  kNavGnssGateReopened = 1u << 8,  // with kNavGnssAided: the fix re-opened the gate after gated ones, P raised
  kNavGnssBeforeArmed = 1u << 9,   // with kNavGnssAided: NIS above the gate, used as the gate was not armed, P raised
  kNavNoVelocity = 1u << 10,       // the velocity is not known (a reference trajectory without one): not scored
  kNavInitialState = 1u << 11,     // feedback: the initial state of the array (alignment or config), valid at
                                   // the last IMU epoch not after its stamp; uninitialised nodes start from it
};

// A navigation solution: attitude C_b^n, ENU velocity, geodetic position.
// Covariance order: [phi_E phi_N phi_U dV_E dV_N dV_U dL dlambda dh].
struct NavSolution {
  MessageHeader header;
  ProducerName producer;
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d vel_enu = Eigen::Vector3d::Zero();
  Eigen::Vector3d llh = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  std::uint32_t flags = 0;
  std::uint32_t imus_used = 0;
  std::uint64_t imus_mask = 0;  // bit i: IMU i entered this solution (0: not stated)
};

// An error-state estimate with its covariance, as layers 1 and 3 produce.
// Only the leading `dim` entries are meaningful.
struct ErrorStateEstimate {
  MessageHeader header;
  ProducerName producer;
  std::uint32_t imu_index = 0;
  std::uint32_t dim = 0;
  Eigen::Matrix<double, kMaxErrorStates, 1> x = Eigen::Matrix<double, kMaxErrorStates, 1>::Zero();
  Eigen::Matrix<double, kMaxErrorStates, kMaxErrorStates> covariance =
      Eigen::Matrix<double, kMaxErrorStates, kMaxErrorStates>::Zero();
  double nis = 0.0;  // normalised innovation squared of the update behind x (0: none)
  bool valid = true;
};

enum class HealthLevel : std::uint8_t { Ok = 0, Degraded = 1, Fault = 2 };

// Health and decisions of a node: a dropped IMU, a gated fix, a filter fault.
struct HealthStatus {
  MessageHeader header;
  ProducerName node;
  HealthLevel level = HealthLevel::Ok;
  std::uint32_t imus_used = 0;
  std::uint32_t imus_configured = 0;
  FixedString<160> text;
};

// The closed set of message types a port can carry. The order of the
// alternatives is part of the ABI and of the DDS type mapping.
using Message = std::variant<ImuSample, GnssFix, NavSolution, ErrorStateEstimate, HealthStatus>;

enum class MessageType : std::uint8_t {
  Imu = 0,
  Gnss = 1,
  Nav = 2,
  ErrorState = 3,
  Health = 4,
};
inline constexpr int kMessageTypeCount = 5;

template <class T>
constexpr MessageType messageTypeOf();
template <> constexpr MessageType messageTypeOf<ImuSample>() { return MessageType::Imu; }
template <> constexpr MessageType messageTypeOf<GnssFix>() { return MessageType::Gnss; }
template <> constexpr MessageType messageTypeOf<NavSolution>() { return MessageType::Nav; }
template <> constexpr MessageType messageTypeOf<ErrorStateEstimate>() { return MessageType::ErrorState; }
template <> constexpr MessageType messageTypeOf<HealthStatus>() { return MessageType::Health; }

inline MessageType messageType(const Message& m) { return static_cast<MessageType>(m.index()); }

std::string_view messageTypeName(MessageType t);
bool parseMessageType(std::string_view name, MessageType& out);

inline const MessageHeader& header(const Message& m) {
  return std::visit([](const auto& v) -> const MessageHeader& { return v.header; }, m);
}
inline MessageHeader& header(Message& m) {
  return std::visit([](auto& v) -> MessageHeader& { return v.header; }, m);
}

}  // namespace imanav

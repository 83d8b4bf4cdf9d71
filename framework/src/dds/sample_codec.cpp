#include "imanav/dds/sample_codec.hpp"

#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>

#include "error_state_estimate.h"
#include "gnss_fix.h"
#include "health_status.h"
#include "imu_sample.h"
#include "nav_solution.h"
#include "topic_types.hpp"

namespace imanav::dds {

namespace {

// Every generated topic struct starts with its envelope.
static_assert(offsetof(imanav_dds_idl_ImuSampleTopic, envelope) == 0);
static_assert(offsetof(imanav_dds_idl_GnssFixTopic, envelope) == 0);
static_assert(offsetof(imanav_dds_idl_NavSolutionTopic, envelope) == 0);
static_assert(offsetof(imanav_dds_idl_ErrorStateEstimateTopic, envelope) == 0);
static_assert(offsetof(imanav_dds_idl_HealthStatusTopic, envelope) == 0);

template <class Matrix, std::size_t N>
void toArray(const Matrix& m, double (&out)[N]) {
  static_assert(Matrix::SizeAtCompileTime == static_cast<int>(N));
  std::memcpy(out, m.data(), sizeof out);
}

template <class Matrix, std::size_t N>
void fromArray(const double (&in)[N], Matrix& m) {
  static_assert(Matrix::SizeAtCompileTime == static_cast<int>(N));
  std::memcpy(m.data(), in, sizeof in);
}

template <std::size_t Cap, std::size_t N>
void toChars(const FixedString<Cap>& s, char (&out)[N]) {
  static_assert(N >= Cap, "the IDL char array must hold the string and its NUL");
  std::memset(out, 0, N);
  std::memcpy(out, s.view().data(), s.view().size());
}

template <std::size_t Cap, std::size_t N>
bool fromChars(const char (&in)[N], FixedString<Cap>& s) {
  const std::size_t len = ::strnlen(in, N);
  if (len == N || len > FixedString<Cap>::capacity()) return false;
  s.assign(std::string_view(in, len));
  return true;
}

template <class Sample>
void toHeader(const MessageHeader& h, Sample& s) {
  s.header.t = h.t;
  s.header.seq = h.seq;
}

template <class Sample>
void fromHeader(const Sample& s, MessageHeader& h) {
  h.t = s.header.t;
  h.seq = s.header.seq;
}

void encode(const ImuSample& m, imanav_dds_idl_ImuSampleTopic& s) {
  toHeader(m.header, s);
  s.imu_index = m.imu_index;
  toArray(m.specific_force, s.specific_force);
  toArray(m.angular_rate, s.angular_rate);
}

void encode(const GnssFix& m, imanav_dds_idl_GnssFixTopic& s) {
  toHeader(m.header, s);
  toArray(m.llh, s.llh);
  toArray(m.vel_enu, s.vel_enu);
  toArray(m.pos_std_enu, s.pos_std_enu);
  toArray(m.vel_std_enu, s.vel_std_enu);
  s.valid = m.valid;
  s.has_velocity = m.has_velocity;
}

void encode(const NavSolution& m, imanav_dds_idl_NavSolutionTopic& s) {
  toHeader(m.header, s);
  toChars(m.producer, s.producer);
  toArray(m.q_nb.coeffs(), s.q_nb);
  toArray(m.vel_enu, s.vel_enu);
  toArray(m.llh, s.llh);
  toArray(m.covariance, s.covariance);
  s.flags = m.flags;
  s.imus_used = m.imus_used;
  s.imus_mask = m.imus_mask;
}

void encode(const ErrorStateEstimate& m, imanav_dds_idl_ErrorStateEstimateTopic& s) {
  toHeader(m.header, s);
  toChars(m.producer, s.producer);
  s.imu_index = m.imu_index;
  s.dim = m.dim;
  toArray(m.x, s.x);
  toArray(m.covariance, s.covariance);
  s.nis = m.nis;
  s.valid = m.valid;
}

void encode(const HealthStatus& m, imanav_dds_idl_HealthStatusTopic& s) {
  toHeader(m.header, s);
  toChars(m.node, s.node);
  s.level = static_cast<std::uint8_t>(m.level);
  s.imus_used = m.imus_used;
  s.imus_configured = m.imus_configured;
  toChars(m.text, s.text);
}

const char* decode(const imanav_dds_idl_ImuSampleTopic& s, ImuSample& m) {
  fromHeader(s, m.header);
  m.imu_index = s.imu_index;
  fromArray(s.specific_force, m.specific_force);
  fromArray(s.angular_rate, m.angular_rate);
  return nullptr;
}

// A received boolean by its byte: a peer's value other than 0 or 1 must not
// be loaded as bool (undefined behaviour); it makes the sample malformed.
bool receivedBool(const bool& field, bool& out) {
  static_assert(sizeof(bool) == 1);
  unsigned char byte = 0;
  std::memcpy(&byte, &field, 1);
  out = byte == 1;
  return byte <= 1;
}

const char* decode(const imanav_dds_idl_GnssFixTopic& s, GnssFix& m) {
  fromHeader(s, m.header);
  fromArray(s.llh, m.llh);
  fromArray(s.vel_enu, m.vel_enu);
  fromArray(s.pos_std_enu, m.pos_std_enu);
  fromArray(s.vel_std_enu, m.vel_std_enu);
  if (!receivedBool(s.valid, m.valid)) return "GnssFix.valid is not 0 or 1";
  if (!receivedBool(s.has_velocity, m.has_velocity)) return "GnssFix.has_velocity is not 0 or 1";
  return nullptr;
}

const char* decode(const imanav_dds_idl_NavSolutionTopic& s, NavSolution& m) {
  fromHeader(s, m.header);
  if (!fromChars(s.producer, m.producer)) return "NavSolution.producer is not NUL-terminated";
  fromArray(s.q_nb, m.q_nb.coeffs());
  fromArray(s.vel_enu, m.vel_enu);
  fromArray(s.llh, m.llh);
  fromArray(s.covariance, m.covariance);
  m.flags = s.flags;
  m.imus_used = s.imus_used;
  m.imus_mask = s.imus_mask;
  return nullptr;
}

const char* decode(const imanav_dds_idl_ErrorStateEstimateTopic& s, ErrorStateEstimate& m) {
  fromHeader(s, m.header);
  if (!fromChars(s.producer, m.producer)) return "ErrorStateEstimate.producer is not NUL-terminated";
  if (s.dim > static_cast<std::uint32_t>(kMaxErrorStates)) return "ErrorStateEstimate.dim is above 15";
  m.imu_index = s.imu_index;
  m.dim = s.dim;
  fromArray(s.x, m.x);
  fromArray(s.covariance, m.covariance);
  m.nis = s.nis;
  if (!receivedBool(s.valid, m.valid)) return "ErrorStateEstimate.valid is not 0 or 1";
  return nullptr;
}

const char* decode(const imanav_dds_idl_HealthStatusTopic& s, HealthStatus& m) {
  fromHeader(s, m.header);
  if (!fromChars(s.node, m.node)) return "HealthStatus.node is not NUL-terminated";
  if (!fromChars(s.text, m.text)) return "HealthStatus.text is not NUL-terminated";
  if (s.level > static_cast<std::uint8_t>(HealthLevel::Fault)) return "HealthStatus.level is not 0, 1 or 2";
  m.level = static_cast<HealthLevel>(s.level);
  m.imus_used = s.imus_used;
  m.imus_configured = s.imus_configured;
  return nullptr;
}

template <class T>
struct SampleOf;
template <> struct SampleOf<ImuSample> { using type = imanav_dds_idl_ImuSampleTopic; };
template <> struct SampleOf<GnssFix> { using type = imanav_dds_idl_GnssFixTopic; };
template <> struct SampleOf<NavSolution> { using type = imanav_dds_idl_NavSolutionTopic; };
template <> struct SampleOf<ErrorStateEstimate> { using type = imanav_dds_idl_ErrorStateEstimateTopic; };
template <> struct SampleOf<HealthStatus> { using type = imanav_dds_idl_HealthStatusTopic; };

template <class T>
const char* decodeAs(const void* sample, Message& out) {
  auto& m = out.emplace<T>();
  return decode(*static_cast<const typename SampleOf<T>::type*>(sample), m);
}

}  // namespace

void SampleBuffer::FreeDeleter::operator()(std::byte* p) const { std::free(p); }

SampleBuffer::SampleBuffer(MessageType type, std::size_t count)
    : type_(type), count_(count), sample_size_(topicType(type).sample_size) {
  // calloc's alignment suits every generated struct (doubles and 64-bit
  // integers at most), and each struct's size is a multiple of its alignment.
  storage_.reset(static_cast<std::byte*>(std::calloc(count_ ? count_ : 1, sample_size_)));
  if (!storage_) throw std::bad_alloc();
}

void encodeEnvelope(const StreamEnvelope& envelope, void* sample) {
  auto& e = *static_cast<imanav_dds_idl_StreamEnvelope*>(sample);
  e.writer_id = envelope.writer_id;
  e.stream_seq = envelope.seq;
  e.kind = static_cast<imanav_dds_idl_StreamKind>(envelope.kind);
  e.watermark = envelope.watermark;
  e.channel = envelope.channel;
}

bool decodeEnvelope(const void* sample, StreamEnvelope& envelope) {
  const auto& e = *static_cast<const imanav_dds_idl_StreamEnvelope*>(sample);
  // The enum's bytes as an integer: a value outside the IDL enum (a peer's
  // garbage) must not be loaded as the enum type (undefined behaviour).
  static_assert(sizeof(e.kind) == sizeof(std::uint32_t));
  std::uint32_t kind = 0;
  std::memcpy(&kind, &e.kind, sizeof kind);
  if (kind > static_cast<std::uint32_t>(StreamKind::End)) return false;
  envelope.writer_id = e.writer_id;
  envelope.seq = e.stream_seq;
  envelope.kind = static_cast<StreamKind>(kind);
  envelope.watermark = e.watermark;
  envelope.channel = e.channel;
  return true;
}

void encodeMessage(const Message& message, void* sample) {
  std::visit(
      [sample](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        encode(m, *static_cast<typename SampleOf<T>::type*>(sample));
      },
      message);
}

const char* decodeMessage(MessageType type, const void* sample, Message& out) {
  switch (type) {
    case MessageType::Imu: return decodeAs<ImuSample>(sample, out);
    case MessageType::Gnss: return decodeAs<GnssFix>(sample, out);
    case MessageType::Nav: return decodeAs<NavSolution>(sample, out);
    case MessageType::ErrorState: return decodeAs<ErrorStateEstimate>(sample, out);
    case MessageType::Health: return decodeAs<HealthStatus>(sample, out);
  }
  return "unknown message type";
}

}  // namespace imanav::dds

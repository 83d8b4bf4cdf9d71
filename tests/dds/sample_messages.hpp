#pragma once
// Deterministic messages of every type for the DDS tests and the helper
// process, with values that catch any conversion that is not bit-exact
// (NaN payloads, signed zeros, subnormals, infinities, extreme integers),
// and a field-by-field bit comparison.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "imanav/runtime/messages.hpp"

namespace imanav::dds::test {

// The k-th awkward double of sample i.
inline double awkward(int i, int k) {
  switch ((i + k) % 8) {
    case 0: return std::bit_cast<double>(0x7ff8'0000'dead'beefull + static_cast<std::uint64_t>(i));  // NaN payload
    case 1: return -0.0;
    case 2: return std::numeric_limits<double>::denorm_min() * (i + 1);
    case 3: return -std::numeric_limits<double>::infinity();
    case 4: return std::nextafter(1.0, 2.0) * (k + 1);
    case 5: return std::numeric_limits<double>::max();
    case 6: return 0.1 * i - 3.0 * k;
    default: return std::numeric_limits<double>::lowest();
  }
}

template <class Matrix>
void fillAwkward(Matrix& m, int i, int offset) {
  for (int k = 0; k < m.size(); ++k) m.data()[k] = awkward(i, offset + k);
}

inline Message sampleMessage(MessageType type, int i) {
  const Timestamp t = 1'000'000'000LL + 10'000'000LL * i;
  const std::uint64_t seq = 1000u + static_cast<std::uint64_t>(i);
  switch (type) {
    case MessageType::Imu: {
      ImuSample m;
      m.header = {t, seq};
      m.imu_index = static_cast<std::uint32_t>(i % 32);
      fillAwkward(m.specific_force, i, 0);
      fillAwkward(m.angular_rate, i, 3);
      return m;
    }
    case MessageType::Gnss: {
      GnssFix m;
      m.header = {t, seq};
      fillAwkward(m.llh, i, 0);
      fillAwkward(m.vel_enu, i, 3);
      fillAwkward(m.pos_std_enu, i, 6);
      fillAwkward(m.vel_std_enu, i, 9);
      m.valid = i % 2 == 0;
      m.has_velocity = i % 3 != 0;
      return m;
    }
    case MessageType::Nav: {
      NavSolution m;
      m.header = {t, seq};
      m.producer = "three_layer/" + std::to_string(i) + std::string(40, 'x');  // truncated to 47
      fillAwkward(m.q_nb.coeffs(), i, 0);
      fillAwkward(m.vel_enu, i, 4);
      fillAwkward(m.llh, i, 7);
      fillAwkward(m.covariance, i, 10);
      m.flags = 0x5Au + static_cast<std::uint32_t>(i);
      m.imus_used = static_cast<std::uint32_t>(i % 33);
      m.imus_mask = 0x8000'0000'0000'0001ull ^ static_cast<std::uint64_t>(i);
      return m;
    }
    case MessageType::ErrorState: {
      ErrorStateEstimate m;
      m.header = {t, seq};
      m.producer = i % 2 ? "" : "local_filter_3";
      m.imu_index = static_cast<std::uint32_t>(i);
      m.dim = static_cast<std::uint32_t>(i % 16);
      fillAwkward(m.x, i, 0);
      fillAwkward(m.covariance, i, 15);
      m.nis = awkward(i, 99);
      m.valid = i % 2 == 1;
      return m;
    }
    case MessageType::Health: {
      HealthStatus m;
      m.header = {t, seq};
      m.node = "compensation";
      m.level = static_cast<HealthLevel>(i % 3);
      m.imus_used = static_cast<std::uint32_t>(i);
      m.imus_configured = 0xFFFF'FFFFu;
      m.text = "IMU " + std::to_string(i) + " excluded: \"NIS\" above gate; ünïcode ok" + std::string(200, '.');
      return m;
    }
  }
  return ImuSample{};
}

template <class Matrix>
bool sameBits(const Matrix& a, const Matrix& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// "" when a and b are equal bit for bit, else the first field that differs.
inline std::string bitDifference(const Message& a, const Message& b) {
  if (a.index() != b.index()) return "message type";
  if (header(a).t != header(b).t) return "header.t";
  if (header(a).seq != header(b).seq) return "header.seq";
  if (const auto* x = std::get_if<ImuSample>(&a)) {
    const auto& y = std::get<ImuSample>(b);
    if (x->imu_index != y.imu_index) return "imu_index";
    if (!sameBits(x->specific_force, y.specific_force)) return "specific_force";
    if (!sameBits(x->angular_rate, y.angular_rate)) return "angular_rate";
  } else if (const auto* x = std::get_if<GnssFix>(&a)) {
    const auto& y = std::get<GnssFix>(b);
    if (!sameBits(x->llh, y.llh)) return "llh";
    if (!sameBits(x->vel_enu, y.vel_enu)) return "vel_enu";
    if (!sameBits(x->pos_std_enu, y.pos_std_enu)) return "pos_std_enu";
    if (!sameBits(x->vel_std_enu, y.vel_std_enu)) return "vel_std_enu";
    if (x->valid != y.valid || x->has_velocity != y.has_velocity) return "flags";
  } else if (const auto* x = std::get_if<NavSolution>(&a)) {
    const auto& y = std::get<NavSolution>(b);
    if (!(x->producer == y.producer)) return "producer";
    if (!sameBits(x->q_nb.coeffs(), y.q_nb.coeffs())) return "q_nb";
    if (!sameBits(x->vel_enu, y.vel_enu)) return "vel_enu";
    if (!sameBits(x->llh, y.llh)) return "llh";
    if (!sameBits(x->covariance, y.covariance)) return "covariance";
    if (x->flags != y.flags) return "flags";
    if (x->imus_used != y.imus_used) return "imus_used";
    if (x->imus_mask != y.imus_mask) return "imus_mask";
  } else if (const auto* x = std::get_if<ErrorStateEstimate>(&a)) {
    const auto& y = std::get<ErrorStateEstimate>(b);
    if (!(x->producer == y.producer)) return "producer";
    if (x->imu_index != y.imu_index) return "imu_index";
    if (x->dim != y.dim) return "dim";
    if (!sameBits(x->x, y.x)) return "x";
    if (!sameBits(x->covariance, y.covariance)) return "covariance";
    if (std::memcmp(&x->nis, &y.nis, sizeof(double)) != 0) return "nis";
    if (x->valid != y.valid) return "valid";
  } else if (const auto* x = std::get_if<HealthStatus>(&a)) {
    const auto& y = std::get<HealthStatus>(b);
    if (!(x->node == y.node)) return "node";
    if (x->level != y.level) return "level";
    if (x->imus_used != y.imus_used) return "imus_used";
    if (x->imus_configured != y.imus_configured) return "imus_configured";
    if (!(x->text == y.text)) return "text";
  }
  return "";
}

}  // namespace imanav::dds::test

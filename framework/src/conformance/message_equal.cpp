#include "imanav/conformance/message_equal.hpp"

#include <cstring>

namespace imanav::conformance {

namespace {

template <class M>
bool sameBits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

bool same(const MessageHeader& a, const MessageHeader& b) { return a.t == b.t && a.seq == b.seq; }

bool same(const ImuSample& a, const ImuSample& b) {
  return same(a.header, b.header) && a.imu_index == b.imu_index && sameBits(a.specific_force, b.specific_force) &&
         sameBits(a.angular_rate, b.angular_rate);
}

bool same(const GnssFix& a, const GnssFix& b) {
  return same(a.header, b.header) && sameBits(a.llh, b.llh) && sameBits(a.vel_enu, b.vel_enu) &&
         sameBits(a.pos_std_enu, b.pos_std_enu) && sameBits(a.vel_std_enu, b.vel_std_enu) && a.valid == b.valid &&
         a.has_velocity == b.has_velocity;
}

bool same(const NavSolution& a, const NavSolution& b) {
  return same(a.header, b.header) && a.producer == b.producer && sameBits(a.q_nb.coeffs(), b.q_nb.coeffs()) &&
         sameBits(a.vel_enu, b.vel_enu) && sameBits(a.llh, b.llh) && sameBits(a.covariance, b.covariance) &&
         a.flags == b.flags && a.imus_used == b.imus_used && a.imus_mask == b.imus_mask;
}

bool same(const ErrorStateEstimate& a, const ErrorStateEstimate& b) {
  return same(a.header, b.header) && a.producer == b.producer && a.imu_index == b.imu_index && a.dim == b.dim &&
         sameBits(a.x, b.x) && sameBits(a.covariance, b.covariance) &&
         std::memcmp(&a.nis, &b.nis, sizeof a.nis) == 0 && a.valid == b.valid;
}

bool same(const HealthStatus& a, const HealthStatus& b) {
  return same(a.header, b.header) && a.node == b.node && a.level == b.level && a.imus_used == b.imus_used &&
         a.imus_configured == b.imus_configured && a.text == b.text;
}

}  // namespace

bool sameMessage(const Message& a, const Message& b) {
  if (a.index() != b.index()) return false;
  return std::visit([&b](const auto& x) { return same(x, std::get<std::decay_t<decltype(x)>>(b)); }, a);
}

}  // namespace imanav::conformance

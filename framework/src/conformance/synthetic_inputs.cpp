#include "synthetic_inputs.hpp"

#include <algorithm>
#include <cmath>

#include "imanav/nav/earth.hpp"

namespace imanav::conformance::detail {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Message make(MessageType type, Timestamp t, std::uint64_t seq, int channel) {
  const Eigen::Vector3d llh = syntheticPosition();
  switch (type) {
    case MessageType::Imu: {
      ImuSample s;
      s.header = {t, seq};
      s.imu_index = static_cast<std::uint32_t>(channel);
      s.specific_force = {0.0, 0.0, nav::normalGravity(llh[0], llh[2])};
      s.angular_rate = {0.0, nav::wgs84::kOmegaIe * std::cos(llh[0]), nav::wgs84::kOmegaIe * std::sin(llh[0])};
      return s;
    }
    case MessageType::Gnss: {
      GnssFix g;
      g.header = {t, seq};
      g.llh = llh;
      g.pos_std_enu = {1.0, 1.0, 2.0};
      g.vel_std_enu = {0.1, 0.1, 0.1};
      return g;
    }
    case MessageType::Nav: {
      NavSolution n;
      n.header = {t, seq};
      n.producer.assign("conformance");
      n.llh = llh;
      n.covariance.diagonal() << 1e-4, 1e-4, 1e-3, 1e-2, 1e-2, 1e-2, 1e-12, 1e-12, 1.0;
      n.flags = kNavHasAttitude | kNavHasCovariance;
      n.imus_used = 1;
      return n;
    }
    case MessageType::ErrorState: {
      ErrorStateEstimate e;
      e.header = {t, seq};
      e.producer.assign("conformance");
      e.imu_index = static_cast<std::uint32_t>(channel);
      e.dim = kMaxErrorStates;
      e.covariance.setIdentity();
      return e;
    }
    case MessageType::Health: {
      HealthStatus h;
      h.header = {t, seq};
      h.node.assign("conformance");
      h.imus_used = 1;
      h.imus_configured = 1;
      h.text.assign("ok");
      return h;
    }
  }
  return ImuSample{};
}

bool fast(MessageType t) { return t == MessageType::Imu || t == MessageType::Nav || t == MessageType::ErrorState; }

}  // namespace

Eigen::Vector3d syntheticPosition() { return {30.5 * kDeg, 114.3 * kDeg, 20.0}; }

std::vector<SyntheticInput> syntheticInputs(const PortList& ports, const SyntheticOptions& o) {
  std::vector<SyntheticInput> out;
  int port = 0;
  for (const auto& p : ports) {
    if (p.direction != PortDirection::Input) continue;
    const double rate = fast(p.type) ? o.fast_rate_hz : o.slow_rate_hz;
    const auto count = static_cast<std::uint64_t>(std::floor(o.seconds * rate + 1e-9));
    const int channels = p.multi ? o.multi_channels : 1;
    for (int c = 0; c < channels; ++c) {
      for (std::uint64_t k = 1; k <= count; ++k) {
        out.push_back({port, c, make(p.type, fromSeconds(static_cast<double>(k) / rate), k - 1, c)});
      }
    }
    ++port;
  }
  std::stable_sort(out.begin(), out.end(), [](const SyntheticInput& a, const SyntheticInput& b) {
    const Timestamp ta = header(a.message).t, tb = header(b.message).t;
    if (ta != tb) return ta < tb;
    if (a.port != b.port) return a.port < b.port;
    return a.channel < b.channel;
  });
  return out;
}

}  // namespace imanav::conformance::detail

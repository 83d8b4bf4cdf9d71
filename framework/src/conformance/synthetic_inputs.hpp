#pragma once
// Synthetic input streams for a node's declared input ports: a stationary,
// level IMU (body axes = ENU) at a fixed position, GNSS fixes and navigation
// solutions at that position, zero error states with identity covariance.
#include <vector>

#include "imanav/runtime/ports.hpp"

namespace imanav::conformance::detail {

struct SyntheticInput {
  int port = 0;     // input port index
  int channel = 0;  // fan-in channel
  Message message;
};

struct SyntheticOptions {
  double seconds = 20.0;
  int multi_channels = 3;     // channels fed into a fan-in input port
  double fast_rate_hz = 100;  // IMU, Nav, ErrorState
  double slow_rate_hz = 1;    // GNSS, Health
};

// Every input port gets its stream(s); sorted by (time, port, channel).
std::vector<SyntheticInput> syntheticInputs(const PortList& ports, const SyntheticOptions& o);

// The fixed position of the synthetic data: lat, lon [rad], height [m].
Eigen::Vector3d syntheticPosition();

}  // namespace imanav::conformance::detail

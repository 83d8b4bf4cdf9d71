#pragma once
// Pieces shared by the executors (private to the runtime library).
#include <string>

#include "imanav/runtime/executor.hpp"

namespace imanav::detail {

// Flattened input index of (port, channel) of a node, used to order
// simultaneous messages identically in every executor.
struct InputIndex {
  std::vector<int> port_offset;  // first flat index of each input port
  int total = 0;

  explicit InputIndex(const NodeInstance& n) {
    for (int c : n.input_channels) {
      port_offset.push_back(total);
      total += c;
    }
  }
  int flat(int port, int channel) const { return port_offset[port] + channel; }
};

// Checks an emission against the node's declared ports; throws RuntimeFault.
// `in_feedback`: the node is handling a feedback input (PortSpec::feedback),
// where emitting is not allowed.
void checkEmission(const NodeInstance& n, int port, const Message& m, Timestamp now, bool in_feedback);

// start() every node (of `local`, when given) in topological order; on
// failure stop() those started.
void startAll(Graph& g, const std::vector<bool>* local = nullptr);
void stopAll(Graph& g, const std::vector<bool>* local = nullptr) noexcept;

}  // namespace imanav::detail

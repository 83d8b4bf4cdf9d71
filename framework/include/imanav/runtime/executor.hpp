#pragma once
// Executors run a built graph. Both deliver to every node its inputs in the
// same order, (timestamp, input port, channel, arrival), so the deterministic
// single-thread executor and the threaded executor produce identical results.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "imanav/runtime/graph.hpp"

namespace imanav {

struct RunStats {
  std::uint64_t delivered = 0;   // messages handed to nodes
  std::uint64_t emitted = 0;     // messages produced by nodes
  std::uint64_t dropped = 0;     // real-time overflow drops (never in replay)
  Timestamp first_time = 0;
  Timestamp last_time = 0;
  double wall_seconds = 0.0;
  bool interrupted = false;
};

struct RunOptions {
  // Called now and then with the simulation time reached (progress line).
  std::function<void(Timestamp)> progress;
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual RunStats run(Graph& graph, const RunOptions& options = {}) = 0;
};

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec);

// Cooperative stop (SIGINT): executors finish the current step, then flush
// every node (finish/stop) so that nothing already written is lost.
void requestStop();
bool stopRequested();
void clearStopRequest();

// Thrown when a node misbehaves at run time (emits on an unknown port, a
// wrong type, or into the past).
class RuntimeFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace imanav

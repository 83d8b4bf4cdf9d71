#pragma once
// Executors run a built graph. Both deliver to every node its inputs in the
// same order, (timestamp, input port, channel, arrival), so the deterministic
// single-thread executor and the threaded executor produce identical results.
#include <atomic>
#include <chrono>
#include <optional>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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
  // With RunOptions::profile: seconds spent in each node's process/emitNext
  // (by node index; deterministic executor only).
  std::vector<double> node_seconds;
  // Split graphs (Deployment): links to other processes.
  std::uint64_t remote_gaps = 0;   // samples missing in remote streams
  std::uint64_t remote_lost = 0;   // remote producers lost before their end
  std::uint64_t remote_refused = 0;  // remote samples refused: malformed, or not of the link's producer
};

struct RunOptions {
  // Called now and then with the simulation time reached (progress line).
  std::function<void(Timestamp)> progress;
  // Time every node's work (imanav bench); costs two clock reads per message.
  bool profile = false;
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual RunStats run(Graph& graph, const RunOptions& options = {}) = 0;
};

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec);

struct Deployment;
// The threaded executor running only the nodes of `deployment.process`,
// linked to the others through `deployment.transport` (docs/distributed.md).
std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec, const Deployment& deployment);

// Cooperative stop (SIGINT): executors finish the current step, then flush
// every node (finish/stop) so that nothing already written is lost.
// Real-time pacing of this process's sources (threaded executor with
// `realtime: true`): a source message stamped t is due at
// wall0 + (t - t0) / speed. Set when the first source emits; empty before and
// in replay. For latency measurements (plugins/latency_probe).
struct RealtimeSchedule {
  std::chrono::steady_clock::time_point wall0;
  Timestamp t0 = 0;
  double speed = 1.0;
  std::chrono::steady_clock::time_point due(Timestamp t) const {
    return wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(toSeconds(t - t0) / speed));
  }
};
std::optional<RealtimeSchedule> realtimeSchedule();
void setRealtimeSchedule(const RealtimeSchedule& s);  // the first call of a run wins
void clearRealtimeSchedule();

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

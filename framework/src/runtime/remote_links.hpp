#pragma once
// The threaded executor's links to the parts of a split graph that run in
// other processes (Deployment): a RemoteSink per output port of a local node
// read elsewhere, a RemoteSource per output port of a remote node read here.
// Private to the runtime library.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "imanav/runtime/deployment.hpp"
#include "imanav/runtime/executor.hpp"

namespace imanav::detail {

// The inputs of the local nodes, as the remote sources feed them.
class LocalInputs {
 public:
  virtual bool shouldAbort() const = 0;
  // Whether the queue of `r` has room for a message now (else the source
  // holds it until the consumer takes, or lets the queue grow).
  virtual bool hasRoom(const Route& r) = 0;
  // Never waits: a full queue grows (or, with overflow drop_oldest, drops
  // its oldest message). Call after hasRoom().
  virtual void push(const Route& r, const Message& m, RunStats& stats) = 0;
  // The source feeding `r` is held back by a full queue: its consumer is to
  // know before it sleeps (it lets the queue grow if it sleeps long).
  virtual void held(const Route& r) = 0;
  // Watermark `w`, or with `close` the end, of the channel of `r`; `lost`:
  // ended because its producer was lost.
  virtual void advance(const Route& r, Timestamp w, bool close, bool lost) = 0;
  // Whether a message at `t` comes after all the consumer of `r` promised downstream.
  virtual bool canResume(const Route& r, Timestamp t) = 0;
  // Reopens the lost channel of `r` (Node::inputResumed).
  virtual void reopen(const Route& r) = 0;

 protected:
  ~LocalInputs() = default;
};

struct SinkLink {  // an output port of a local node read in other processes
  int port = 0;
  bool all_channels = false;  // a remote node reads the whole array port
  std::vector<int> channels;  // else these channels
  std::unique_ptr<RemoteSink> sink;
  Timestamp watermark = std::numeric_limits<Timestamp>::min();
  bool watermark_pending = false;  // not yet sent (flush())
  bool wants(int channel) const {
    return all_channels || std::find(channels.begin(), channels.end(), channel) != channels.end();
  }
};

struct SourceLink {  // an output port of a remote node read here
  int node = 0;
  std::shared_ptr<spdlog::logger> log;  // of that node
  std::unique_ptr<RemoteSource> source;
  std::vector<std::vector<Route>> by_channel;  // into local nodes, per channel
  std::vector<Route> every_channel;            // into local nodes, whole port
  std::mutex mutex;  // one drain() at a time
  bool lost = false;   // its producer was lost and has not come back
  bool ended = false;  // its END came
  std::uint64_t refused = 0;
  // A message its consumer had no room for: it waits here, and the rest in
  // the transport (whose reliable writer then waits: flow control across
  // processes), until the consumer takes from the queue.
  RemoteSource::Event event;  // the one being handled, or held
  bool held = false;
  std::atomic<bool> stalled{false};
};

// Calls f(route) for every local route of `link`, or of its channel `channel` only.
template <class F>
void forRoutes(const SourceLink& link, int channel, F&& f) {
  if (channel >= 0) {
    if (channel < static_cast<int>(link.by_channel.size()))
      for (const Route& r : link.by_channel[static_cast<std::size_t>(channel)]) f(r);
  } else {
    for (const auto& c : link.by_channel)
      for (const Route& r : c) f(r);
  }
  for (const Route& r : link.every_channel) f(r);
}

class RemoteLinks {
 public:
  // Makes the links of every output port that crosses the process boundary
  // (`local`: the nodes of this process) and connects the transport; none
  // without a deployment.
  void open(const Graph& g, const Deployment* deployment, const std::vector<bool>& local);
  void close();

  std::size_t sourceCount() const { return sources_.size(); }
  // Feeds the remote sources into the local inputs until they end, the run
  // aborts or stop() is called: each as its data arrives, on the
  // transport's thread (no thread of ours wakes in between), and all of
  // them every 100 ms for what comes without data (a lost producer, a QoS
  // mismatch that times out). An error on the transport's thread is thrown
  // here. per_source[k]: source k's counts.
  void runSources(LocalInputs& inputs);
  // Every source's counts (after stop(), also after close()).
  const std::vector<RunStats>& sourceStats() const { return stats_; }
  // The local routes source k feeds.
  template <class F>
  void forEachRoute(std::size_t k, F&& f) const {
    forRoutes(sources_[k], -1, f);
  }
  // A consumer of source k took from a queue it had filled, or went to
  // sleep: the source goes on if it was held back.
  void resumeIfStalled(std::size_t k, LocalInputs& inputs) {
    if (stalled(k)) drain(k, inputs);
  }
  bool stalled(std::size_t k) const { return sources_[k].stalled.load(); }
  // Ends runSources(), once the local nodes have finished.
  void stop();

  // An emission of local node `node` on output `port`.
  void write(int node, int port, const Message& m, int channel) {
    for (SinkLink& l : sinks_[static_cast<std::size_t>(node)])
      if (l.port == port && l.wants(channel)) l.sink->write(m, channel);
  }
  // Watermark `w`, or with `close` the end, of local node `node`'s outputs.
  // A watermark is sent with the next flush(node) (or before the end):
  // several per batch of hand-overs cost one sample.
  void publish(int node, Timestamp w, bool close);
  // Watermark `w` of output `port` of local node `node` alone (sent as publish()'s).
  void publishPort(int node, int port, Timestamp w);
  void flush(int node);

 private:
  bool resume(SourceLink& link, Timestamp t, LocalInputs& inputs);
  // Hands everything source k has now to the local inputs.
  void drain(std::size_t k, LocalInputs& inputs);
  // False when a message found no room (it is then held).
  bool handle(SourceLink& link, RemoteSource::Event& e, LocalInputs& inputs, RunStats& stats);

  std::vector<std::vector<SinkLink>> sinks_;  // per node
  std::deque<SourceLink> sources_;
  std::vector<RunStats> stats_;  // per source
  std::atomic<bool> done_{false};
  std::mutex poll_mutex_;
  std::condition_variable poll_;     // stop() wakes the poller
  std::exception_ptr listen_error_;  // thrown on the transport's thread (poll_mutex_)
};

}  // namespace imanav::detail

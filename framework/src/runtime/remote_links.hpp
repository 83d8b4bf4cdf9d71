#pragma once
// The threaded executor's links to the parts of a split graph that run in
// other processes (Deployment): a RemoteSink per output port of a local node
// read elsewhere, a RemoteSource per output port of a remote node read here.
// Private to the runtime library.
#include <algorithm>
#include <atomic>
#include <limits>
#include <memory>
#include <vector>

#include "imanav/runtime/deployment.hpp"
#include "imanav/runtime/executor.hpp"

namespace imanav::detail {

// The inputs of the local nodes, as the remote sources feed them.
class LocalInputs {
 public:
  virtual bool shouldAbort() const = 0;
  virtual void push(const Route& r, const Message& m, RunStats& stats) = 0;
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
};

class RemoteLinks {
 public:
  // Makes the links of every output port that crosses the process boundary
  // (`local`: the nodes of this process) and connects the transport; none
  // without a deployment.
  void open(const Graph& g, const Deployment* deployment, const std::vector<bool>& local);
  void close();

  std::size_t sourceCount() const { return sources_.size(); }
  // Feeds remote source `k` into the local inputs until it ends, the run
  // aborts or stop() is called.
  void runSource(std::size_t k, LocalInputs& inputs, RunStats& stats);
  // Ends every runSource(), once the local nodes have finished.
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
  void flush(int node);

 private:
  bool resume(SourceLink& link, Timestamp t, LocalInputs& inputs);

  std::vector<std::vector<SinkLink>> sinks_;  // per node
  std::vector<SourceLink> sources_;
  std::atomic<bool> done_{false};
};

}  // namespace imanav::detail

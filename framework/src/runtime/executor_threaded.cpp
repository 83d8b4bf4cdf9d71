// Threaded executor: a few threads, each running a group of nodes (the
// `thread:` key; by default a source on a thread of its own and every other
// node of the process on "main"), bounded queues per connection.
//
// Each node merges its inputs in (time, input port, channel) order, helped by
// watermarks ("no message at or before t will follow on this channel"), so it
// sees exactly the sequence the deterministic executor would give it, however
// the nodes are grouped. A thread steps its nodes cooperatively: a node whose
// next input is not yet safe, or whose consumers' queues are full, yields to
// the others; the thread sleeps only when none of its nodes can move.
// Hand-overs between threads are batched in replay: a consumer thread is
// woken after a batch of steps or when the producer runs out of work, at once
// in real time and for live sources (SourceNode::live). A channel whose
// watermark reached the end counts as finished (a node whose ordinary inputs
// ended still drains its feedback inputs before it closes). A graph whose
// nodes all land on one thread, with nothing remote and no pacing, is run by
// the deterministic executor: that is the same schedule without queues. The
// links to nodes in other processes are in remote_links.cpp.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "executor_common.hpp"
#include "imanav/runtime/deployment.hpp"
#include "remote_links.hpp"

namespace imanav::detail {

namespace {

constexpr Timestamp kNever = std::numeric_limits<Timestamp>::min();
constexpr Timestamp kEnd = std::numeric_limits<Timestamp>::max();
// How long a full queue whose consumer waits on another input is given to
// drain before it grows (Parks' rule for bounded process networks).
constexpr auto kGrowAfter = std::chrono::milliseconds(50);
// take()'s producer for remote source k: kRemoteProducer - k.
constexpr int kRemoteProducer = -2;
// Steps of one node in a row before its thread turns to the next node.
constexpr int kBurst = 64;
// In replay, a thread wakes the consumers it fed at least every kBatch steps.
constexpr int kBatch = 256;

// Queue of messages bounded by a capacity: a producer steps only while its
// consumers' queues are below it, so one step or one batch of hand-overs may
// go beyond it, never more. Its storage grows as it fills (and is kept), so a
// quiet connection costs little and a busy one allocates only while it warms
// up. The capacity itself grows only to break an artificial deadlock.
class Ring {
 public:
  explicit Ring(std::size_t capacity) : items_(std::min<std::size_t>(capacity, 8)), capacity_(capacity) {}
  std::size_t capacity() const { return capacity_; }
  void grow() { capacity_ *= 2; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ >= capacity_; }
  // Drained to half its capacity: the moment to wake a producer held back by it.
  bool atLowWater() const { return size_ == capacity_ / 2; }
  const Message& front() const { return items_[head_]; }
  void push(const Message& m) {
    if (size_ == items_.size()) reserve(items_.size() * 2);
    items_[(head_ + size_) % items_.size()] = m;
    ++size_;
  }
  void pop() {
    head_ = (head_ + 1) % items_.size();
    --size_;
  }

 private:
  void reserve(std::size_t n) {
    std::vector<Message> bigger(n);
    for (std::size_t k = 0; k < size_; ++k) bigger[k] = items_[(head_ + k) % items_.size()];
    items_.swap(bigger);
    head_ = 0;
  }
  std::vector<Message> items_;
  std::size_t capacity_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

struct Channel {
  explicit Channel(std::size_t capacity) : ring(capacity) {}
  Ring ring;
  Timestamp watermark = kNever;  // future messages have t > watermark
  bool closed = false;
  bool feedback = false;  // PortSpec::feedback: not part of the node's emission bound
  bool lost = false;      // closed because its remote producer was lost (Deployment)
  bool tell_end = false;  // the node is still to hear of the loss (Node::inputEnded)
  bool tell_resume = false;
  int port = 0;
  int channel = 0;
  int producer_thread = -1;  // the local thread feeding it; -1: a remote source
  int producer_node = -1;
  int remote_source = -1;  // the remote source feeding it (RemoteLinks)
  std::uint64_t dropped = 0;
};

struct Inbox {
  std::mutex mutex;
  bool shared = true;  // fed by another thread or process; else only its own thread touches it, unlocked
  // Private and not fed by its own node: the node reads its input in place.
  bool in_place = false;
  bool consumer_waiting = false;  // the node's thread sleeps: it takes nothing until woken
  Timestamp promised = kNever;    // the node's latest published watermark (or processed time)
  std::vector<Channel> channels;  // by flat input index
  int thread = 0;                 // the thread that runs the node
  // Something changed for the node (an input, a watermark, room downstream)
  // since its thread last found it unable to move.
  std::atomic<bool> touched{true};
};

// Holds an inbox's mutex if other threads use the inbox.
class InboxLock {
 public:
  explicit InboxLock(Inbox& inbox) : mutex_(inbox.shared ? &inbox.mutex : nullptr) {
    if (mutex_) mutex_->lock();
  }
  ~InboxLock() { unlock(); }
  InboxLock(const InboxLock&) = delete;
  InboxLock& operator=(const InboxLock&) = delete;
  void unlock() {
    if (mutex_) mutex_->unlock();
    mutex_ = nullptr;
  }

 private:
  std::mutex* mutex_;
};

struct Link {  // one place a node's output lands
  int node;
  int flat;
  int port;  // the output port it comes from
};

// An output port that answers an input port (PortSpec::answers).
struct AnswerPort {
  int port;   // output
  int input;  // input
};

// What a thread hands over to the node of another thread, in the next batch.
struct Outbox {
  int node = -1;
  bool dirty = false;
  std::vector<std::pair<int, Message>> messages;  // (flat input, message)
  struct Mark {
    int flat;
    Timestamp watermark;
    bool close;
  };
  std::vector<Mark> marks;
};

// A thread of the executor and the nodes it runs (in topological order).
struct NodeThread {
  int index = 0;
  std::string name;
  std::vector<int> nodes;
  std::mutex mutex;
  std::condition_variable changed;
  std::uint64_t changes = 0;      // under `mutex`: +1 whenever one of its nodes may move
  std::vector<char> to_wake;      // threads this one fed since it last woke them
  std::vector<int> wake_list;
  int unsignalled_steps = 0;
  std::vector<Outbox> outboxes;   // one per node of another thread this one feeds
  std::vector<int> outbox_of;     // by node, -1 if none
  std::vector<int> dirty;         // outboxes with something to hand over
  RunStats handover;              // drop_oldest at hand-over counts here
};

// Per node, what its thread keeps between steps.
struct NodeRun {
  bool done = false;
  bool first = true;
  bool full = false;  // its last step found a consumer's queue full
  Timestamp published = kNever;
  std::vector<Timestamp> answered;  // per AnswerPort: its latest published watermark
  Message current;
  std::uint64_t ticks = 0;
  std::optional<std::chrono::steady_clock::time_point> due;  // real time: when the source's next epoch is due
  RealtimeSchedule schedule;
};

enum class Step { Progress, Blocked, Full, Waiting, Done };

// The thread a node runs on (docs/performance.md, "Threads").
std::string threadOf(const NodeInstance& n) {
  if (!n.spec.thread.empty()) return n.spec.thread;
  const SourceNode* src = n.node->asSource();
  return src && src->live() ? "source:" + n.spec.id : "main";
}

}  // namespace

std::unique_ptr<Executor> makeDeterministicExecutor();

class ThreadedExecutor final : public Executor, private LocalInputs {
 public:
  explicit ThreadedExecutor(const ExecutorSpec& spec, const Deployment* deployment = nullptr)
      : spec_(spec), deployment_(deployment ? std::optional<Deployment>(*deployment) : std::nullopt) {}

  RunStats run(Graph& graph, const RunOptions& options) override {
    graph_ = &graph;
    const auto wall_start = std::chrono::steady_clock::now();
    const int count = static_cast<int>(graph.nodes().size());
    failure_ = nullptr;
    aborted_ = false;
    findLocalNodes(graph);
    makeThreads(graph);
    // One thread, nothing remote, no pacing: that is the deterministic
    // executor's schedule, run by it (no queues, no watermarks).
    if (threads_.size() == 1 && !deployment_ && !spec_.realtime) return makeDeterministicExecutor()->run(graph, options);
    makeInboxes(graph);
    makeLocalLinks(graph);
    makeOutboxes(graph);
    runs_.assign(static_cast<std::size_t>(count), NodeRun{});
    findAnswerPorts(graph);
    schedule_.reset();
    remote_.open(graph, deployment_ ? &*deployment_ : nullptr, local_);
    for (std::size_t k = 0; k < remote_.sourceCount(); ++k) {
      remote_.forEachRoute(k, [&](const Route& r) {
        if (local_[static_cast<std::size_t>(r.node)])
          inboxes_[r.node]->channels[indices_[r.node].flat(r.port, r.channel)].remote_source = static_cast<int>(k);
      });
    }

    clearRealtimeSchedule();
    startAll(graph, &local_);
    std::vector<RunStats> per_node(count);
    std::vector<std::thread> readers;
    if (remote_.sourceCount() > 0) {
      readers.emplace_back([this] {
        try {
          remote_.runSources(*this);
        } catch (...) {
          fail(std::current_exception());
        }
      });
    }
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < threads_.size(); ++k) {
      workers.emplace_back([this, k, &per_node, &options] {
        try {
          runThread(static_cast<int>(k), per_node, options);
        } catch (...) {
          fail(std::current_exception());
        }
      });
    }
    for (auto& t : workers) t.join();
    remote_.stop();
    for (auto& t : readers) t.join();
    stopAll(graph, &local_);
    remote_.close();
    if (failure_) std::rethrow_exception(failure_);
    RunStats stats = totals(per_node, remote_.sourceStats());
    for (const auto& t : threads_) stats.dropped += t->handover.dropped;
    stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return stats;
  }

 private:
  // The nodes this process runs: all of them, or those of the deployment's process.
  void findLocalNodes(const Graph& graph) {
    const int count = static_cast<int>(graph.nodes().size());
    local_.assign(static_cast<std::size_t>(count), true);
    if (!deployment_) return;
    for (int i = 0; i < count; ++i)
      local_[static_cast<std::size_t>(i)] = processOf(graph.nodes()[i].spec) == deployment_->process;
  }

  void findAnswerPorts(const Graph& graph) {
    answers_.assign(graph.nodes().size(), {});
    for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
      const auto& ports = graph.nodes()[i].plugin->ports;
      int output = 0;
      for (const auto& p : ports) {
        if (p.direction != PortDirection::Output) continue;
        const int port = output++;
        if (p.answers.empty()) continue;
        int input = 0, found = -1;
        for (const auto& q : ports) {
          if (q.direction != PortDirection::Input) continue;
          if (q.name == p.answers) found = input;
          ++input;
        }
        if (found < 0 || port >= 64) {
          throw RuntimeFault("node '" + graph.nodes()[i].spec.id + "': output port '" + p.name + "' answers '" +
                             p.answers + "', which is not an input port of its plugin");
        }
        answers_[i].push_back({port, found});
      }
      runs_[i].answered.assign(answers_[i].size(), kNever);
    }
  }

  // A thread per distinct thread name of the local nodes, in the order of
  // their first node.
  void makeThreads(const Graph& graph) {
    threads_.clear();
    thread_of_.assign(graph.nodes().size(), -1);
    std::map<std::string, int> index;
    for (int i : graph.topologicalOrder()) {
      if (!local_[static_cast<std::size_t>(i)]) continue;
      const std::string name = threadOf(graph.nodes()[i]);
      auto [it, added] = index.emplace(name, static_cast<int>(threads_.size()));
      if (added) {
        threads_.push_back(std::make_unique<NodeThread>());
        threads_.back()->name = name;
        threads_.back()->index = it->second;
      }
      threads_[static_cast<std::size_t>(it->second)]->nodes.push_back(i);
      thread_of_[static_cast<std::size_t>(i)] = it->second;
    }
    for (auto& t : threads_) t->to_wake.assign(threads_.size(), 0);
  }

  // A channel per input channel of every node; fan-in channels that no
  // connection uses are closed from the start.
  void makeInboxes(const Graph& graph) {
    const int count = static_cast<int>(graph.nodes().size());
    inboxes_.clear();
    inboxes_.reserve(count);
    indices_.clear();
    for (int i = 0; i < count; ++i) {
      const NodeInstance& n = graph.nodes()[i];
      auto inbox = std::make_unique<Inbox>();
      inbox->thread = thread_of_[static_cast<std::size_t>(i)];
      InputIndex idx(n);
      inbox->channels.reserve(idx.total);
      for (std::size_t p = 0; p < n.input_channels.size(); ++p) {
        for (int c = 0; c < n.input_channels[p]; ++c) {
          inbox->channels.emplace_back(static_cast<std::size_t>(spec_.queue_capacity));
          inbox->channels.back().port = static_cast<int>(p);
          inbox->channels.back().channel = c;
          inbox->channels.back().feedback = n.input_feedback[p];
        }
      }
      inboxes_.push_back(std::move(inbox));
      indices_.emplace_back(n);
    }
    for (int i = 0; i < count; ++i) {
      std::vector<bool> used(inboxes_[i]->channels.size(), false);
      for (int m = 0; m < count; ++m) {
        for (const auto& out : graph.nodes()[m].outputs) {
          auto mark = [&](const Route& r) {
            if (r.node != i) return;
            const int flat = indices_[i].flat(r.port, r.channel);
            used[static_cast<std::size_t>(flat)] = true;
            if (local_[static_cast<std::size_t>(m)]) {
              inboxes_[i]->channels[flat].producer_thread = thread_of_[m];
              inboxes_[i]->channels[flat].producer_node = m;
            }
          };
          for (const auto& ch : out.by_channel) std::for_each(ch.begin(), ch.end(), mark);
          std::for_each(out.every_channel.begin(), out.every_channel.end(), mark);
        }
      }
      for (std::size_t k = 0; k < used.size(); ++k) inboxes_[i]->channels[k].closed = !used[k];
      inboxes_[i]->shared = false;
      for (std::size_t k = 0; k < used.size(); ++k) {
        if (used[k] && inboxes_[i]->channels[k].producer_thread != inboxes_[i]->thread) inboxes_[i]->shared = true;
      }
      inboxes_[i]->in_place = !inboxes_[i]->shared;
      for (const auto& c : inboxes_[i]->channels) {
        if (c.producer_node == i) inboxes_[i]->in_place = false;
      }
    }
  }

  // Per local node, the distinct local channels its outputs feed.
  void makeLocalLinks(const Graph& graph) {
    const int count = static_cast<int>(graph.nodes().size());
    links_.assign(count, {});
    for (int i = 0; i < count; ++i) {
      if (!local_[static_cast<std::size_t>(i)]) continue;
      const auto& outputs = graph.nodes()[i].outputs;
      for (std::size_t p = 0; p < outputs.size(); ++p) {
        const auto& out = outputs[p];
        auto add = [&](const Route& r) {
          if (!local_[static_cast<std::size_t>(r.node)]) return;
          Link l{r.node, indices_[r.node].flat(r.port, r.channel), static_cast<int>(p)};
          for (const auto& e : links_[i]) {
            if (e.node == l.node && e.flat == l.flat) return;
          }
          links_[i].push_back(l);
        };
        for (const auto& ch : out.by_channel) std::for_each(ch.begin(), ch.end(), add);
        std::for_each(out.every_channel.begin(), out.every_channel.end(), add);
      }
    }
  }

  void makeOutboxes(const Graph& graph) {
    for (auto& t : threads_) {
      t->outbox_of.assign(graph.nodes().size(), -1);
      for (int i : t->nodes) {
        for (const Link& l : links_[i]) {
          const int k = thread_of_[static_cast<std::size_t>(l.node)];
          if (k == thread_of_[static_cast<std::size_t>(i)] || t->outbox_of[l.node] >= 0) continue;
          t->outbox_of[l.node] = static_cast<int>(t->outboxes.size());
          t->outboxes.emplace_back();
          t->outboxes.back().node = l.node;
        }
      }
    }
  }

  static RunStats totals(const std::vector<RunStats>& per_node, const std::vector<RunStats>& per_source) {
    RunStats stats;
    for (const auto& s : per_source) {
      stats.remote_gaps += s.remote_gaps;
      stats.remote_lost += s.remote_lost;
      stats.remote_refused += s.remote_refused;
      stats.dropped += s.dropped;
    }
    stats.first_time = kEnd;
    for (const auto& s : per_node) {
      stats.delivered += s.delivered;
      stats.emitted += s.emitted;
      stats.dropped += s.dropped;
      stats.interrupted |= s.interrupted;
      if (s.delivered || s.emitted) {
        stats.first_time = std::min(stats.first_time, s.first_time);
        stats.last_time = std::max(stats.last_time, s.last_time);
      }
    }
    if (stats.first_time == kEnd) stats.first_time = 0;
    return stats;
  }

  class NodeOutput final : public Output {
   public:
    NodeOutput(ThreadedExecutor& ex, int node, RunStats& stats) : ex_(ex), node_(node), stats_(stats) {}
    void emit(int port, const Message& m, int channel) override {
      const NodeInstance& n = ex_.graph_->nodes()[node_];
      checkEmission(n, port, m, now_, in_feedback_);
      if ((no_answer_ >> port) & 1u) {
        throw RuntimeFault("node '" + n.spec.id + "' emitted on output #" + std::to_string(port) +
                           ", which answers an input, while it owed no answer (Node::owesAnswer) and handled another "
                           "input; its consumers were told nothing would come before that input's next message");
      }
      ++stats_.emitted;
      const auto& routes = n.outputs[port];
      if (channel >= 0 && channel < static_cast<int>(routes.by_channel.size())) {
        for (const Route& r : routes.by_channel[channel]) ex_.deliver(r, m, stats_, ex_.thread_of_[static_cast<std::size_t>(node_)]);
      }
      for (const Route& r : routes.every_channel) ex_.deliver(r, m, stats_, ex_.thread_of_[static_cast<std::size_t>(node_)]);
      ex_.remote_.write(node_, port, m, channel);
    }
    Timestamp now() const override { return now_; }
    RunStats& stats() { return stats_; }
    Timestamp now_ = 0;
    bool in_feedback_ = false;
    std::uint64_t no_answer_ = 0;  // bit p: output p answers an input and may not emit now

   private:
    ThreadedExecutor& ex_;
    int node_;
    RunStats& stats_;
  };

  void fail(std::exception_ptr e) {
    {
      std::lock_guard lock(failure_mutex_);
      if (!failure_) failure_ = e;
    }
    aborted_ = true;
    for (std::size_t k = 0; k < threads_.size(); ++k) wakeNow(static_cast<int>(k));
  }

  // A failed node aborts everything; a stop request (SIGINT) only stops the
  // sources, and every other node drains and finishes normally.
  bool shouldAbort() const override { return aborted_.load(std::memory_order_relaxed); }

  // Thread `k` has something new to look at.
  void wakeNow(int k) {
    NodeThread& t = *threads_[static_cast<std::size_t>(k)];
    {
      std::lock_guard lock(t.mutex);
      ++t.changes;
    }
    t.changed.notify_one();
  }

  // From thread `self` (-1: a remote source's reader): thread `k` is to look
  // again, now or with the next batch.
  void wake(int self, int k) {
    if (k == self) return;  // its own pass goes on
    if (self < 0) return wakeNow(k);
    NodeThread& t = *threads_[static_cast<std::size_t>(self)];
    if (!t.to_wake[static_cast<std::size_t>(k)]) {
      t.to_wake[static_cast<std::size_t>(k)] = 1;
      t.wake_list.push_back(k);
    }
  }

  // Hands the batch over: each consumer's inbox is locked once for all its
  // messages and watermarks, then its thread is woken.
  void handOver(NodeThread& t) {
    for (int b : t.dirty) {
      Outbox& o = t.outboxes[static_cast<std::size_t>(b)];
      Inbox& inbox = *inboxes_[o.node];
      {
        InboxLock lock(inbox);
        for (auto& [flat, m] : o.messages) {
          Channel& ch = inbox.channels[flat];
          if (ch.ring.full() && spec_.overflow == "drop_oldest") dropOldest(o.node, ch, t.handover);
          ch.ring.push(m);
        }
        for (const Outbox::Mark& mk : o.marks) {
          Channel& ch = inbox.channels[mk.flat];
          if (mk.close) ch.closed = true;
          else ch.watermark = std::max(ch.watermark, mk.watermark);
        }
      }
      inbox.touched = true;
      o.messages.clear();
      o.marks.clear();
      o.dirty = false;
      wake(t.index, inbox.thread);
    }
    t.dirty.clear();
    for (int i : t.nodes) remote_.flush(i);
    for (int k : t.wake_list) {
      t.to_wake[static_cast<std::size_t>(k)] = 0;
      wakeNow(k);
    }
    t.wake_list.clear();
    t.unsignalled_steps = 0;
  }

  // An emission of a local node, on thread `self`, into local node r.node. The producer found room before its step; a step that
  // emits more than the room there was grows the queue.
  void deliver(const Route& r, const Message& m, RunStats& stats, int self) {
    if (!local_[static_cast<std::size_t>(r.node)]) return;  // served by a RemoteSink
    const int flat = indices_[r.node].flat(r.port, r.channel);
    if (Outbox* o = outboxTo(self, r.node)) {
      o->messages.emplace_back(flat, m);
      return;
    }
    Inbox& inbox = *inboxes_[r.node];
    InboxLock lock(inbox);
    Channel& ch = inbox.channels[flat];
    if (ch.ring.full() && spec_.overflow == "drop_oldest") dropOldest(r.node, ch, stats);
    ch.ring.push(m);
    inbox.touched = true;
  }

  // The outbox of the calling thread to node `node` on another thread (marked
  // for the next hand-over), or null when the node is on this thread.
  Outbox* outboxTo(int self, int node) {
    NodeThread& t = *threads_[static_cast<std::size_t>(self)];
    const int b = t.outbox_of[static_cast<std::size_t>(node)];
    if (b < 0) return nullptr;
    Outbox& o = t.outboxes[static_cast<std::size_t>(b)];
    if (!o.dirty) {
      o.dirty = true;
      t.dirty.push_back(b);
    }
    return &o;
  }

  void dropOldest(int node, Channel& ch, RunStats& stats) {
    ch.ring.pop();
    ++ch.dropped;
    ++stats.dropped;
    if (ch.dropped == 1 || ch.dropped % 1000 == 0) {
      graph_->nodes()[node].context.log->warn(
          "input queue full (capacity {}): dropped the oldest message, {} dropped so far on this input",
          spec_.queue_capacity, ch.dropped);
    }
  }

  // A remote source (RemoteLinks, on the transport's thread or a consumer's)
  // pushes into a queue with room; else it holds its message until the
  // consumer takes from the queue (take()), or, if the consumer sleeps
  // kGrowAfter meanwhile (it waits for another input, which may be behind
  // this very source), grows the queue (growForSources(), Parks' rule).
  // Nothing is ever dropped in replay.
  bool hasRoom(const Route& r) override {
    if (!local_[static_cast<std::size_t>(r.node)] || spec_.overflow == "drop_oldest") return true;
    Inbox& inbox = *inboxes_[r.node];
    std::lock_guard lock(inbox.mutex);
    return !inbox.channels[indices_[r.node].flat(r.port, r.channel)].ring.full();
  }

  void held(const Route& r) override {
    if (local_[static_cast<std::size_t>(r.node)]) wake(-1, inboxes_[r.node]->thread);
  }

  void push(const Route& r, const Message& m, RunStats& stats) override {
    if (!local_[static_cast<std::size_t>(r.node)]) return;
    Inbox& inbox = *inboxes_[r.node];
    {
      std::lock_guard lock(inbox.mutex);
      Channel& ch = inbox.channels[indices_[r.node].flat(r.port, r.channel)];
      if (ch.ring.full()) {
        if (spec_.overflow == "drop_oldest") {
          dropOldest(r.node, ch, stats);
        } else {
          ch.ring.grow();
          graph_->nodes()[r.node].context.log->debug("input queue grown to {} messages to keep the graph moving",
                                                     ch.ring.capacity());
        }
      }
      ch.ring.push(m);
    }
    inbox.touched = true;
    wake(-1, inbox.thread);
  }

  // Whether every local queue node i feeds has room for its next step.
  bool outputsHaveRoom(int i) {
    if (spec_.overflow == "drop_oldest") return true;
    for (const Link& l : links_[i]) {
      Inbox& inbox = *inboxes_[l.node];
      InboxLock lock(inbox);
      if (inbox.channels[l.flat].ring.full()) return false;
    }
    return true;
  }

  // Tells every consumer of node `i` that nothing at or before `w` follows.
  void publish(int i, Timestamp w, bool close) {
    for (const Link& l : links_[i]) mark(i, l, w, close);
    remote_.publish(i, w, close);
  }

  // The watermark of output `port` of node i alone.
  void publishPort(int i, int port, Timestamp w) {
    for (const Link& l : links_[i])
      if (l.port == port) mark(i, l, w, false);
    remote_.publishPort(i, port, w);
  }

  void mark(int i, const Link& l, Timestamp w, bool close) {
    if (Outbox* o = outboxTo(thread_of_[static_cast<std::size_t>(i)], l.node)) {
      o->marks.push_back({l.flat, w, close});
      return;
    }
    Inbox& inbox = *inboxes_[l.node];
    InboxLock lock(inbox);
    Channel& ch = inbox.channels[l.flat];
    if (close) ch.closed = true;
    else if (w > ch.watermark) ch.watermark = w;
    inbox.touched = true;
  }

  // The ports of node i that answer an input and owe nothing: nothing comes
  // on them before the input's next message (PortSpec::answers). True if a
  // watermark moved.
  bool publishAnswers(int i, NodeRun& run) {
    const auto& answers = answers_[static_cast<std::size_t>(i)];
    if (answers.empty()) return false;
    bool moved = false;
    for (std::size_t k = 0; k < answers.size(); ++k) {
      const AnswerPort& a = answers[k];
      Timestamp w = run.published;
      if (!graph_->nodes()[i].node->owesAnswer(a.port)) {
        Inbox& inbox = *inboxes_[i];
        InboxLock lock(inbox);
        w = std::max(w, nextMessageTime(inbox, a.input) - 1);
      }
      if (w <= run.answered[k]) continue;
      run.answered[k] = w;
      publishPort(i, a.port, w);
      moved = true;
    }
    return moved;
  }

  // The earliest time a message can still have on input port `port`.
  static Timestamp nextMessageTime(const Inbox& inbox, int port) {
    Timestamp next = kEnd;
    for (const Channel& c : inbox.channels) {
      if (c.port != port) continue;
      if (!c.ring.empty()) next = std::min(next, header(c.ring.front()).t);
      else if (!c.closed && c.watermark != kEnd) next = std::min(next, c.watermark + 1);
    }
    return next;
  }

  // The thread's loop: steps its nodes until all of them are done.
  void runThread(int k, std::vector<RunStats>& per_node, const RunOptions& options) {
    NodeThread& t = *threads_[static_cast<std::size_t>(k)];
    std::vector<NodeOutput> outs;
    outs.reserve(t.nodes.size());
    for (int i : t.nodes) outs.emplace_back(*this, i, per_node[static_cast<std::size_t>(i)]);
    std::size_t remaining = t.nodes.size();
    const int first_source = firstSource();
    while (remaining > 0 && !shouldAbort()) {
      std::uint64_t seen;
      {
        std::lock_guard lock(t.mutex);
        seen = t.changes;
      }
      bool progress = false, full = false;
      std::optional<std::chrono::steady_clock::time_point> due;
      for (std::size_t j = 0; j < t.nodes.size() && !shouldAbort(); ++j) {
        const int i = t.nodes[j];
        NodeRun& run = runs_[static_cast<std::size_t>(i)];
        if (run.done) continue;
        SourceNode* src = graph_->nodes()[i].node->asSource();
        if (!src && !inboxes_[i]->touched.exchange(false)) {
          full = full || run.full;  // still held back: its queues may have to grow (sleep())
          continue;
        }
        // A live source's or real-time epoch is handed over at once.
        const bool at_once = spec_.realtime || (src && src->live());
        for (int b = 0; b < kBurst; ++b) {
          const Step s = src ? stepSource(i, run, outs[j], options, i == first_source)
                             : stepNode(i, run, outs[j]);
          run.full = s == Step::Full;
          if (s == Step::Progress || s == Step::Done) {
            progress = true;
            if (at_once || ++t.unsignalled_steps >= kBatch) handOver(t);
          }
          if (s == Step::Done) --remaining;
          if (s == Step::Full) full = true;
          if (s == Step::Waiting) due = due ? std::min(*due, *run.due) : *run.due;
          if (s != Step::Progress) break;
          if (at_once || b + 1 == kBurst) {
            inboxes_[i]->touched = true;  // more may be waiting: its turn comes again
            break;
          }
        }
      }
      handOver(t);
      if (progress || remaining == 0) continue;
      sleep(t, seen, due, full);
    }
  }

  // Nothing of thread t can move: sleep until a producer, consumer or
  // watermark changes something (or a real-time epoch is due). A node held
  // back by a full queue whose consumer sleeps too grows it after kGrowAfter.
  void sleep(NodeThread& t, std::uint64_t seen, std::optional<std::chrono::steady_clock::time_point> due, bool full) {
    setWaiting(t, true);
    const bool held = remoteHeld(t);
    bool timed_out = false;
    {
      std::unique_lock lock(t.mutex);
      auto moved = [&] { return t.changes != seen || shouldAbort(); };
      if (due) timed_out = !t.changed.wait_until(lock, *due, moved);
      else if (full || held) timed_out = !t.changed.wait_for(lock, kGrowAfter, moved);
      else t.changed.wait(lock, moved);
    }
    setWaiting(t, false);
    if (timed_out && full) growHeldQueues(t);
    if (timed_out && held) growForSources(t);
  }

  void setWaiting(NodeThread& t, bool waiting) {
    for (int i : t.nodes) {
      Inbox& inbox = *inboxes_[i];
      InboxLock lock(inbox);
      inbox.consumer_waiting = waiting;
    }
  }

  // Whether a remote source is held back by a full queue of a node of t.
  bool remoteHeld(const NodeThread& t) const {
    for (int i : t.nodes)
      for (const Channel& ch : inboxes_[i]->channels)
        if (ch.remote_source >= 0 && remote_.stalled(static_cast<std::size_t>(ch.remote_source))) return true;
    return false;
  }

  // Thread t slept kGrowAfter while remote sources were held back by full
  // queues of its nodes: the queues grow, and the sources go on.
  void growForSources(NodeThread& t) {
    for (int i : t.nodes) {
      Inbox& inbox = *inboxes_[i];
      for (Channel& ch : inbox.channels) {
        if (ch.remote_source < 0 || !remote_.stalled(static_cast<std::size_t>(ch.remote_source))) continue;
        {
          InboxLock lock(inbox);
          if (!ch.ring.full()) continue;
          ch.ring.grow();
        }
        graph_->nodes()[i].context.log->debug("input queue grown to {} messages to keep the graph moving",
                                              ch.ring.capacity());
        remote_.resumeIfStalled(static_cast<std::size_t>(ch.remote_source), *this);
      }
    }
  }

  // Every node of t held back by a full queue is stepped again (a queue
  // that grew may have passed its low-water mark without telling its
  // producer), and queues whose consumers sleep, or are on t, grow.
  void growHeldQueues(NodeThread& t) {
    for (int i : t.nodes) {
      if (!runs_[static_cast<std::size_t>(i)].full) continue;
      inboxes_[i]->touched = true;
      for (const Link& l : links_[i]) {
        Inbox& inbox = *inboxes_[l.node];
        InboxLock lock(inbox);
        Channel& ch = inbox.channels[l.flat];
        // A consumer on this very thread is as stuck as its producer.
        if (!ch.ring.full() || (!inbox.consumer_waiting && inbox.thread != t.index)) continue;
        ch.ring.grow();
        inboxes_[i]->touched = true;
        graph_->nodes()[l.node].context.log->debug("input queue grown to {} messages to keep the graph moving",
                                                   ch.ring.capacity());
      }
    }
  }

  // One epoch of source i, if it is due and its consumers have room.
  Step stepSource(int i, NodeRun& run, NodeOutput& out, const RunOptions& options, bool reports_progress) {
    SourceNode& src = *graph_->nodes()[i].node->asSource();
    RunStats& stats = out.stats();
    std::optional<Timestamp> t;
    if (stopRequested()) stats.interrupted = true;
    else t = src.nextTime();
    if (!t) {
      if (!shouldAbort()) src.finish();  // as the deterministic executor: every node's finish()
      publish(i, kEnd, true);
      run.done = true;
      return Step::Done;
    }
    if (run.first) {
      stats.first_time = *t;
      run.first = false;
      if (spec_.realtime) {
        std::lock_guard lock(schedule_mutex_);
        if (!schedule_) schedule_ = RealtimeSchedule{std::chrono::steady_clock::now(), *t, spec_.speed};
        setRealtimeSchedule(*schedule_);
        run.schedule = *schedule_;
      }
    }
    if (spec_.realtime) {
      const auto due = run.schedule.due(*t);
      if (std::chrono::steady_clock::now() < due) {
        run.due = due;
        return Step::Waiting;
      }
    }
    if (!outputsHaveRoom(i)) return Step::Full;
    out.now_ = *t;
    src.emitNext(out);
    stats.last_time = *t;
    const auto next = src.nextTime();
    publish(i, next ? *next - 1 : kEnd, false);
    if (options.progress && reports_progress && (++run.ticks & 0x3ff) == 0) options.progress(*t);
    return Step::Progress;
  }

  int firstSource() const {
    for (int i : graph_->topologicalOrder()) {
      if (graph_->nodes()[i].node->asSource() && local_[static_cast<std::size_t>(i)]) return i;
    }
    return -1;
  }

  // A pending loss/resume notice of one channel: +1 ended, -1 resumed, 0 none.
  static int takeNotice(Inbox& inbox, int& port, int& channel) {
    for (Channel& c : inbox.channels) {
      if (c.tell_end && c.ring.empty()) {
        c.tell_end = false;
        port = c.port, channel = c.channel;
        return 1;
      }
      if (c.tell_resume) {
        c.tell_resume = false;
        port = c.port, channel = c.channel;
        return -1;
      }
    }
    return 0;
  }

  // Watermark or end of a channel fed from another process.
  void advance(const Route& r, Timestamp w, bool close, bool lost) override {
    Inbox& inbox = *inboxes_[r.node];
    {
      std::lock_guard lock(inbox.mutex);
      Channel& ch = inbox.channels[indices_[r.node].flat(r.port, r.channel)];
      if (close) {
        if (ch.closed) return;
        ch.closed = true;
        ch.lost = lost;
        ch.tell_end = lost;
      } else if (w > ch.watermark) {
        ch.watermark = w;
      } else {
        return;
      }
    }
    inbox.touched = true;
    wake(-1, inbox.thread);
  }

  bool canResume(const Route& r, Timestamp t) override {
    Inbox& inbox = *inboxes_[r.node];
    std::lock_guard lock(inbox.mutex);
    return t > inbox.promised;
  }

  // The channel takes up its producer where its consumer's promise ends.
  void reopen(const Route& r) override {
    Inbox& inbox = *inboxes_[r.node];
    {
      std::lock_guard lock(inbox.mutex);
      Channel& ch = inbox.channels[indices_[r.node].flat(r.port, r.channel)];
      ch.closed = ch.lost = ch.tell_end = false;
      ch.tell_resume = true;
      ch.watermark = inbox.promised;
    }
    inbox.touched = true;
    wake(-1, inbox.thread);
  }

  // Nothing at or before the returned time can still arrive on the node's
  // ordinary (non-feedback) inputs, so nothing at or before it can be emitted.
  static Timestamp ordinaryBound(const Inbox& inbox) {
    Timestamp low = kEnd;
    for (const Channel& c : inbox.channels) {
      if (c.feedback) continue;
      const Timestamp bound = !c.ring.empty() ? header(c.ring.front()).t - 1 : (c.closed ? kEnd : c.watermark);
      low = std::min(low, bound);
    }
    return low;
  }

  // The channel with the earliest message if it is safe to take, -1 if it
  // is not yet (or there is none), -2 once every input has ended.
  static int safeInput(const Inbox& inbox) {
    int pick = -1;
    bool all_done = true;
    Timestamp best = kEnd;
    for (std::size_t k = 0; k < inbox.channels.size(); ++k) {
      const Channel& ch = inbox.channels[k];
      if (!ch.ring.empty()) {
        all_done = false;
        const Timestamp t = header(ch.ring.front()).t;
        if (pick < 0 || t < best) best = t, pick = static_cast<int>(k);
      } else if (!ch.closed && ch.watermark != kEnd) {
        all_done = false;
      }
    }
    if (all_done) return -2;
    if (pick < 0) return -1;
    // A feedback message stamped t precedes ordinary inputs stamped > t:
    // the channel is safe once everything before `best` is known.
    for (const Channel& ch : inbox.channels) {
      const Timestamp needed = ch.feedback ? best - 1 : best;
      if (ch.ring.empty() && !ch.closed && ch.watermark < needed) return -1;
    }
    return pick;
  }

  // One input of node i, if it is safe to take and its consumers have room;
  // else, what can no longer come from the node is told downstream (so that
  // a loop closed through a feedback input moves on).
  Step stepNode(int i, NodeRun& run, NodeOutput& out) {
    NodeInstance& n = graph_->nodes()[i];
    Inbox& inbox = *inboxes_[i];
    const bool room = outputsHaveRoom(i);
    int pick;
    Timestamp low = kEnd;
    int notice = 0, notice_port = 0, notice_channel = 0;
    int producer = -1;
    {
      InboxLock lock(inbox);
      pick = safeInput(inbox);
      // A feedback input is taken without room downstream: its handler
      // cannot emit, and a loop whose queues are all full moves on by it.
      if (pick == -1 || (pick >= 0 && !room && !inbox.channels[static_cast<std::size_t>(pick)].feedback)) {
        const Timestamp bound = ordinaryBound(inbox);
        const bool more = bound > run.published;
        if (more) {
          run.published = bound;
          inbox.promised = std::max(inbox.promised, bound);
        }
        lock.unlock();
        if (more) publish(i, bound, false);
        if (!publishAnswers(i, run) && !more) return pick == -1 ? Step::Blocked : Step::Full;
        return Step::Progress;
      }
      notice = takeNotice(inbox, notice_port, notice_channel);
      if (pick >= 0 && !inbox.in_place) {
        run.current = inbox.channels[pick].ring.front();
        take(inbox, inbox.channels[pick], header(run.current).t, low, producer);
      }
    }
    resumeProducer(i, producer);  // it may wait for room: there is plenty now
    if (notice != 0) {  // a remote producer was lost or came back (Deployment)
      out.in_feedback_ = true;
      if (notice > 0) n.node->inputEnded(notice_port, notice_channel);
      else n.node->inputResumed(notice_port, notice_channel);
      out.in_feedback_ = false;
    }
    if (pick < 0) {
      if (!shouldAbort()) n.node->finish();
      publish(i, kEnd, true);
      run.done = true;
      return Step::Done;
    }
    RunStats& stats = out.stats();
    Channel& ch = inbox.channels[pick];
    const Message& m = inbox.in_place ? ch.ring.front() : run.current;
    const Timestamp t = header(m).t;
    if (run.first) stats.first_time = t, run.first = false;
    stats.last_time = t;
    out.now_ = t;
    out.in_feedback_ = ch.feedback;
    out.no_answer_ = 0;
    for (const AnswerPort& a : answers_[static_cast<std::size_t>(i)])
      if (ch.port != a.input && !n.node->owesAnswer(a.port)) out.no_answer_ |= std::uint64_t{1} << a.port;
    n.node->process(Input{ch.port, ch.channel, m}, out);
    out.in_feedback_ = false;
    out.no_answer_ = 0;
    ++stats.delivered;
    if (inbox.in_place) {
      take(inbox, ch, t, low, producer);
      resumeProducer(i, producer);
    }
    if (low > run.published) {
      run.published = low;
      publish(i, low, false);
    }
    publishAnswers(i, run);
    return Step::Progress;
  }

  void resumeProducer(int i, int producer) {
    if (producer >= 0) wake(thread_of_[static_cast<std::size_t>(i)], producer);
    else if (producer <= kRemoteProducer) remote_.resumeIfStalled(static_cast<std::size_t>(kRemoteProducer - producer), *this);
  }

  // Removes the front message (stamped t) of the node's channel `ch`: what
  // the node can still receive is then bounded by `low`; `producer` is the
  // thread to wake when the queue drained to its low-water mark, or
  // kRemoteProducer - k for remote source k (resumeProducer()).
  void take(Inbox& inbox, Channel& ch, Timestamp t, Timestamp& low, int& producer) {
    ch.ring.pop();
    if (ch.ring.atLowWater()) {
      if (ch.producer_node >= 0) {
        producer = ch.producer_thread;
        inboxes_[ch.producer_node]->touched = true;
      } else if (ch.remote_source >= 0) {
        producer = kRemoteProducer - ch.remote_source;
      }
    }
    low = ordinaryBound(inbox);
    inbox.promised = std::max(inbox.promised, std::max(t, low));
  }

  ExecutorSpec spec_;
  std::optional<Deployment> deployment_;
  std::vector<bool> local_;  // nodes run by this process
  RemoteLinks remote_;
  Graph* graph_ = nullptr;
  std::vector<std::unique_ptr<NodeThread>> threads_;
  std::vector<int> thread_of_;  // by node, -1 if not local
  std::vector<std::unique_ptr<Inbox>> inboxes_;
  std::vector<InputIndex> indices_;
  std::vector<std::vector<Link>> links_;
  std::vector<std::vector<AnswerPort>> answers_;  // per node
  std::vector<NodeRun> runs_;
  std::mutex schedule_mutex_;
  std::optional<RealtimeSchedule> schedule_;  // real time: shared by the sources, set by the first to start
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
  std::atomic<bool> aborted_{false};
};

}  // namespace imanav::detail

namespace imanav {

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec) {
  if (spec.type == "threaded") return std::make_unique<detail::ThreadedExecutor>(spec);
  return detail::makeDeterministicExecutor();
}

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec, const Deployment& deployment) {
  return std::make_unique<detail::ThreadedExecutor>(spec, &deployment);
}

}  // namespace imanav

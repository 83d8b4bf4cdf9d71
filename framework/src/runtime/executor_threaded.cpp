// Threaded executor: one thread per node, bounded queues per connection.
// Each node merges its inputs in (time, input port, channel) order, helped by
// watermarks ("no message at or before t will follow on this channel"), so it
// sees exactly the sequence the deterministic executor would give it. A
// channel whose watermark reached the end counts as finished (a node whose
// ordinary inputs ended still drains its feedback inputs before it closes).
// The links to nodes in other processes are in remote_links.cpp.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <limits>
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
// drain before it grows (see ThreadedExecutor::push).
constexpr auto kGrowAfter = std::chrono::milliseconds(50);

// Ring of messages, allocated once; grows only to break an artificial
// deadlock (see push()).
class Ring {
 public:
  explicit Ring(std::size_t capacity) : items_(capacity) {}
  std::size_t capacity() const { return items_.size(); }
  void grow() {
    std::vector<Message> bigger(items_.size() * 2);
    for (std::size_t k = 0; k < size_; ++k) bigger[k] = items_[(head_ + k) % items_.size()];
    items_.swap(bigger);
    head_ = 0;
  }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == items_.size(); }
  const Message& front() const { return items_[head_]; }
  void push(const Message& m) {
    items_[(head_ + size_) % items_.size()] = m;
    ++size_;
  }
  void pop() {
    head_ = (head_ + 1) % items_.size();
    --size_;
  }

 private:
  std::vector<Message> items_;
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
  std::uint64_t dropped = 0;
};

struct Inbox {
  std::mutex mutex;
  std::condition_variable changed;
  bool consumer_waiting = false;  // the node waits for a channel to become safe
  Timestamp promised = kNever;    // the node's latest published watermark (or processed time)
  std::vector<Channel> channels;  // by flat input index
};

struct Link {  // one place a node's output lands
  int node;
  int flat;
};

}  // namespace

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
    makeInboxes(graph);
    makeLocalLinks(graph);
    remote_.open(graph, deployment_ ? &*deployment_ : nullptr, local_);

    clearRealtimeSchedule();
    startAll(graph, &local_);
    std::vector<std::thread> threads;
    std::vector<RunStats> per_node(count);
    std::vector<RunStats> per_source(remote_.sourceCount());
    std::vector<std::thread> readers;
    for (std::size_t k = 0; k < remote_.sourceCount(); ++k) {
      readers.emplace_back([this, k, &per_source] {
        try {
          remote_.runSource(k, *this, per_source[k]);
        } catch (...) {
          fail(std::current_exception());
        }
      });
    }
    for (int i = 0; i < count; ++i) {
      if (!local_[static_cast<std::size_t>(i)]) continue;
      threads.emplace_back([this, i, &per_node, &options] {
        try {
          if (graph_->nodes()[i].node->asSource()) runSource(i, per_node[i], options);
          else runNode(i, per_node[i]);
        } catch (...) {
          fail(std::current_exception());
        }
      });
    }
    for (auto& t : threads) t.join();
    remote_.stop();
    for (auto& t : readers) t.join();
    stopAll(graph, &local_);
    remote_.close();
    if (failure_) std::rethrow_exception(failure_);
    RunStats stats = totals(per_node, per_source);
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

  // A channel per input channel of every node; fan-in channels that no
  // connection uses are closed from the start.
  void makeInboxes(const Graph& graph) {
    const int count = static_cast<int>(graph.nodes().size());
    inboxes_.clear();
    inboxes_.reserve(count);
    for (const auto& n : graph.nodes()) {
      auto inbox = std::make_unique<Inbox>();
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
      for (const auto& m : graph.nodes()) {
        for (const auto& out : m.outputs) {
          auto mark = [&](const Route& r) {
            if (r.node == i) used[indices_[i].flat(r.port, r.channel)] = true;
          };
          for (const auto& ch : out.by_channel) std::for_each(ch.begin(), ch.end(), mark);
          std::for_each(out.every_channel.begin(), out.every_channel.end(), mark);
        }
      }
      for (std::size_t k = 0; k < used.size(); ++k) inboxes_[i]->channels[k].closed = !used[k];
    }
  }

  // Per local node, the distinct local channels its outputs feed.
  void makeLocalLinks(const Graph& graph) {
    const int count = static_cast<int>(graph.nodes().size());
    links_.assign(count, {});
    for (int i = 0; i < count; ++i) {
      if (!local_[static_cast<std::size_t>(i)]) continue;
      for (const auto& out : graph.nodes()[i].outputs) {
        auto add = [&](const Route& r) {
          if (!local_[static_cast<std::size_t>(r.node)]) return;
          Link l{r.node, indices_[r.node].flat(r.port, r.channel)};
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

  static RunStats totals(const std::vector<RunStats>& per_node, const std::vector<RunStats>& per_source) {
    RunStats stats;
    for (const auto& s : per_source) {
      stats.remote_gaps += s.remote_gaps;
      stats.remote_lost += s.remote_lost;
      stats.remote_refused += s.remote_refused;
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
      ++stats_.emitted;
      const auto& routes = n.outputs[port];
      if (channel >= 0 && channel < static_cast<int>(routes.by_channel.size())) {
        for (const Route& r : routes.by_channel[channel]) ex_.push(r, m, stats_);
      }
      for (const Route& r : routes.every_channel) ex_.push(r, m, stats_);
      ex_.remote_.write(node_, port, m, channel);
    }
    Timestamp now() const override { return now_; }
    Timestamp now_ = 0;
    bool in_feedback_ = false;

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
    for (auto& inbox : inboxes_) {
      std::lock_guard lock(inbox->mutex);
      inbox->changed.notify_all();
    }
  }

  // A failed node aborts everything; a stop request (SIGINT) only stops the
  // sources, and every other node drains and finishes normally.
  bool shouldAbort() const override { return aborted_.load(std::memory_order_relaxed); }

  void push(const Route& r, const Message& m, RunStats& stats) override {
    if (!local_[static_cast<std::size_t>(r.node)]) return;  // served by a RemoteSink
    Inbox& inbox = *inboxes_[r.node];
    std::unique_lock lock(inbox.mutex);
    Channel& ch = inbox.channels[indices_[r.node].flat(r.port, r.channel)];
    if (ch.ring.full()) {
      if (spec_.overflow == "drop_oldest") {
        ch.ring.pop();
        ++ch.dropped;
        ++stats.dropped;
        if (ch.dropped == 1 || ch.dropped % 1000 == 0) {
          graph_->nodes()[r.node].context.log->warn(
              "input queue full (capacity {}): dropped the oldest message, {} dropped so far on this input",
              spec_.queue_capacity, ch.dropped);
        }
      } else {
        // Block until there is room. If the consumer itself is waiting (for a
        // message or watermark on another input, which may be behind this very
        // producer), blocking could deadlock: grow this queue instead (Parks'
        // rule for bounded process networks). Nothing is ever dropped. Most
        // often what the consumer waits for is only slower and on its way (the
        // local filters behind the IMU stream): growing then would let a source
        // run ahead to the end of the data, memory growing with the run, so
        // the queue grows only if the consumer has not taken from it within
        // kGrowAfter.
        inbox.changed.wait(lock, [&] { return !ch.ring.full() || inbox.consumer_waiting || shouldAbort(); });
        if (shouldAbort()) return;
        if (ch.ring.full()) inbox.changed.wait_for(lock, kGrowAfter, [&] { return !ch.ring.full() || shouldAbort(); });
        if (shouldAbort()) return;
        if (ch.ring.full()) {
          ch.ring.grow();
          graph_->nodes()[r.node].context.log->debug("input queue grown to {} messages to keep the graph moving",
                                                     ch.ring.capacity());
        }
      }
    }
    ch.ring.push(m);
    inbox.changed.notify_all();
  }

  // Tells every consumer of node `i` that nothing at or before `w` follows.
  void publish(int i, Timestamp w, bool close) {
    for (const Link& l : links_[i]) {
      Inbox& inbox = *inboxes_[l.node];
      std::lock_guard lock(inbox.mutex);
      Channel& ch = inbox.channels[l.flat];
      if (close) ch.closed = true;
      else if (w > ch.watermark) ch.watermark = w;
      else continue;
      inbox.changed.notify_all();
    }
    remote_.publish(i, w, close);
  }

  void runSource(int i, RunStats& stats, const RunOptions& options) {
    SourceNode& src = *graph_->nodes()[i].node->asSource();
    NodeOutput out(*this, i, stats);
    const auto wall0 = std::chrono::steady_clock::now();
    bool first = true;
    Timestamp t0 = 0;
    std::uint64_t ticks = 0;
    for (;;) {
      if (shouldAbort()) break;
      if (stopRequested()) {
        stats.interrupted = true;
        break;
      }
      const auto t = src.nextTime();
      if (!t) break;
      if (first) {
        t0 = *t, stats.first_time = *t, first = false;
        if (spec_.realtime) setRealtimeSchedule({wall0, t0, spec_.speed});
      }
      if (spec_.realtime) {
        const auto due = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(toSeconds(*t - t0) / spec_.speed));
        std::this_thread::sleep_until(due);
      }
      out.now_ = *t;
      src.emitNext(out);
      stats.last_time = *t;
      const auto next = src.nextTime();
      publish(i, next ? *next - 1 : kEnd, false);
      if (options.progress && i == firstSource() && (++ticks & 0x3ff) == 0) options.progress(*t);
    }
    if (!shouldAbort()) src.finish();  // as the deterministic executor: every node's finish()
    publish(i, kEnd, true);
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
    inbox.changed.notify_all();
  }

  bool canResume(const Route& r, Timestamp t) override {
    Inbox& inbox = *inboxes_[r.node];
    std::lock_guard lock(inbox.mutex);
    return t > inbox.promised;
  }

  // The channel takes up its producer where its consumer's promise ends.
  void reopen(const Route& r) override {
    Inbox& inbox = *inboxes_[r.node];
    std::lock_guard lock(inbox.mutex);
    Channel& ch = inbox.channels[indices_[r.node].flat(r.port, r.channel)];
    ch.closed = ch.lost = ch.tell_end = false;
    ch.tell_resume = true;
    ch.watermark = inbox.promised;
    inbox.changed.notify_all();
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

  // Waits, holding `lock` on `inbox`, until the channel with the earliest
  // message is safe to take and returns its index; -2 once every input has
  // ended. An abort returns at once (-1, or a channel found before it).
  int waitForInput(int i, Inbox& inbox, std::unique_lock<std::mutex>& lock, Timestamp& published) {
    int pick = -1;
    for (;;) {
      if (shouldAbort()) break;
      pick = -1;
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
      if (all_done) {
        pick = -2;
        break;
      }
      if (pick >= 0) {
        // A feedback message stamped t precedes ordinary inputs stamped
        // > t: the channel is safe once everything before `best` is known.
        bool safe = true;
        for (std::size_t k = 0; k < inbox.channels.size(); ++k) {
          const Channel& ch = inbox.channels[k];
          const Timestamp needed = ch.feedback ? best - 1 : best;
          if (ch.ring.empty() && !ch.closed && ch.watermark < needed) {
            safe = false;
            break;
          }
        }
        if (safe) break;
      }
      // Before waiting, tell consumers what can no longer come from this
      // node, so that a loop closed through a feedback input moves on.
      if (const Timestamp bound = ordinaryBound(inbox); bound > published) {
        published = bound;
        inbox.promised = std::max(inbox.promised, bound);
        lock.unlock();
        publish(i, bound, false);
        lock.lock();
        continue;
      }
      inbox.consumer_waiting = true;
      inbox.changed.notify_all();
      inbox.changed.wait(lock);
      inbox.consumer_waiting = false;
    }
    return pick;
  }

  void runNode(int i, RunStats& stats) {
    NodeInstance& n = graph_->nodes()[i];
    Inbox& inbox = *inboxes_[i];
    NodeOutput out(*this, i, stats);
    Message current;
    bool first = true;
    Timestamp published = kNever;
    for (;;) {
      int pick = -1;
      Timestamp low = kEnd;
      int notice = 0, notice_port = 0, notice_channel = 0;
      {
        std::unique_lock lock(inbox.mutex);
        pick = waitForInput(i, inbox, lock, published);
        if (pick != -1) notice = takeNotice(inbox, notice_port, notice_channel);
        if (pick >= 0) {
          Channel& ch = inbox.channels[pick];
          current = ch.ring.front();
          ch.ring.pop();
          inbox.changed.notify_all();
          low = ordinaryBound(inbox);
          inbox.promised = std::max(inbox.promised, std::max(header(current).t, low));
        }
      }
      if (notice != 0) {  // a remote producer was lost or came back (Deployment)
        out.in_feedback_ = true;
        if (notice > 0) n.node->inputEnded(notice_port, notice_channel);
        else n.node->inputResumed(notice_port, notice_channel);
        out.in_feedback_ = false;
      }
      if (pick < 0) break;
      const Channel& ch = inbox.channels[pick];
      const Timestamp t = header(current).t;
      if (first) stats.first_time = t, first = false;
      stats.last_time = t;
      out.now_ = t;
      out.in_feedback_ = ch.feedback;
      n.node->process(Input{ch.port, ch.channel, current}, out);
      out.in_feedback_ = false;
      ++stats.delivered;
      if (low > published) {
        published = low;
        publish(i, low, false);
      }
    }
    if (!shouldAbort()) n.node->finish();
    publish(i, kEnd, true);
  }

  ExecutorSpec spec_;
  std::optional<Deployment> deployment_;
  std::vector<bool> local_;                       // nodes run by this process
  RemoteLinks remote_;
  Graph* graph_ = nullptr;
  std::vector<std::unique_ptr<Inbox>> inboxes_;
  std::vector<InputIndex> indices_;
  std::vector<std::vector<Link>> links_;
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
  std::atomic<bool> aborted_{false};
};

std::unique_ptr<Executor> makeDeterministicExecutor();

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

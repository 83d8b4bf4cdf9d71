// Threaded executor: one thread per node, bounded queues per connection.
// Each node merges its inputs in (time, input port, channel) order, helped by
// watermarks ("no message at or before t will follow on this channel"), so it
// sees exactly the sequence the deterministic executor would give it.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "executor_common.hpp"

namespace imanav::detail {

namespace {

constexpr Timestamp kNever = std::numeric_limits<Timestamp>::min();
constexpr Timestamp kEnd = std::numeric_limits<Timestamp>::max();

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
  int port = 0;
  int channel = 0;
  std::uint64_t dropped = 0;
};

struct Inbox {
  std::mutex mutex;
  std::condition_variable changed;
  bool consumer_waiting = false;  // the node waits for a channel to become safe
  std::vector<Channel> channels;  // by flat input index
};

struct Link {  // one place a node's output lands
  int node;
  int flat;
};

}  // namespace

class ThreadedExecutor final : public Executor {
 public:
  explicit ThreadedExecutor(const ExecutorSpec& spec) : spec_(spec) {}

  RunStats run(Graph& graph, const RunOptions& options) override {
    graph_ = &graph;
    const auto wall_start = std::chrono::steady_clock::now();
    const int count = static_cast<int>(graph.nodes().size());
    inboxes_.clear();
    inboxes_.reserve(count);
    links_.assign(count, {});
    failure_ = nullptr;
    aborted_ = false;
    for (auto& n : graph.nodes()) {
      auto inbox = std::make_unique<Inbox>();
      InputIndex idx(n);
      inbox->channels.reserve(idx.total);
      for (std::size_t p = 0; p < n.input_channels.size(); ++p) {
        for (int c = 0; c < n.input_channels[p]; ++c) {
          inbox->channels.emplace_back(static_cast<std::size_t>(spec_.queue_capacity));
          inbox->channels.back().port = static_cast<int>(p);
          inbox->channels.back().channel = c;
        }
      }
      inboxes_.push_back(std::move(inbox));
      indices_.emplace_back(n);
    }
    // Fan-in channels that no connection uses are closed from the start.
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
    for (int i = 0; i < count; ++i) {
      for (const auto& out : graph.nodes()[i].outputs) {
        auto add = [&](const Route& r) {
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

    RunStats stats;
    startAll(graph);
    std::vector<std::thread> threads;
    std::vector<RunStats> per_node(count);
    for (int i = 0; i < count; ++i) {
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
    stopAll(graph);
    if (failure_) std::rethrow_exception(failure_);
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
    stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return stats;
  }

 private:
  class NodeOutput final : public Output {
   public:
    NodeOutput(ThreadedExecutor& ex, int node, RunStats& stats) : ex_(ex), node_(node), stats_(stats) {}
    void emit(int port, const Message& m, int channel) override {
      const NodeInstance& n = ex_.graph_->nodes()[node_];
      checkEmission(n, port, m, now_);
      ++stats_.emitted;
      const auto& routes = n.outputs[port];
      if (channel >= 0 && channel < static_cast<int>(routes.by_channel.size())) {
        for (const Route& r : routes.by_channel[channel]) ex_.push(r, m, stats_);
      }
      for (const Route& r : routes.every_channel) ex_.push(r, m, stats_);
    }
    Timestamp now() const override { return now_; }
    Timestamp now_ = 0;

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
  bool shouldAbort() const { return aborted_.load(std::memory_order_relaxed); }

  void push(const Route& r, const Message& m, RunStats& stats) {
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
        // producer), blocking would deadlock: grow this queue instead (Parks'
        // rule for bounded process networks). Nothing is ever dropped.
        inbox.changed.wait(lock, [&] { return !ch.ring.full() || inbox.consumer_waiting || shouldAbort(); });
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
      if (first) t0 = *t, stats.first_time = *t, first = false;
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
    publish(i, kEnd, true);
  }

  int firstSource() const {
    for (int i : graph_->topologicalOrder()) {
      if (graph_->nodes()[i].node->asSource()) return i;
    }
    return -1;
  }

  void runNode(int i, RunStats& stats) {
    NodeInstance& n = graph_->nodes()[i];
    Inbox& inbox = *inboxes_[i];
    NodeOutput out(*this, i, stats);
    Message current;
    bool first = true;
    for (;;) {
      int pick = -1;
      Timestamp low = kEnd;
      {
        std::unique_lock lock(inbox.mutex);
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
            } else if (!ch.closed) {
              all_done = false;
            }
          }
          if (all_done) {
            pick = -2;
            break;
          }
          if (pick >= 0) {
            bool safe = true;
            for (std::size_t k = 0; k < inbox.channels.size(); ++k) {
              const Channel& ch = inbox.channels[k];
              if (ch.ring.empty() && !ch.closed && ch.watermark < best) {
                safe = false;
                break;
              }
            }
            if (safe) break;
          }
          inbox.consumer_waiting = true;
          inbox.changed.notify_all();
          inbox.changed.wait(lock);
          inbox.consumer_waiting = false;
        }
        if (pick >= 0) {
          Channel& ch = inbox.channels[pick];
          current = ch.ring.front();
          ch.ring.pop();
          inbox.changed.notify_all();
          // What this node can still receive bounds what it can still emit.
          for (const Channel& c : inbox.channels) {
            const Timestamp bound = !c.ring.empty() ? header(c.ring.front()).t - 1 : (c.closed ? kEnd : c.watermark);
            low = std::min(low, bound);
          }
        }
      }
      if (pick < 0) break;
      const Channel& ch = inbox.channels[pick];
      const Timestamp t = header(current).t;
      if (first) stats.first_time = t, first = false;
      stats.last_time = t;
      out.now_ = t;
      n.node->process(Input{ch.port, ch.channel, current}, out);
      ++stats.delivered;
      publish(i, low, false);
    }
    if (!shouldAbort()) n.node->finish();
    publish(i, kEnd, true);
  }

  ExecutorSpec spec_;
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

}  // namespace imanav

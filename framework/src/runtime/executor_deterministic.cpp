// Single-thread executor: one global queue ordered by (time, destination
// rank, destination input, arrival). Same input, bit-identical output.
#include <algorithm>
#include <chrono>
#include <deque>
#include <limits>
#include <vector>

#include "executor_common.hpp"

namespace imanav::detail {

class DeterministicExecutor final : public Executor, private Output {
 public:
  RunStats run(Graph& graph, const RunOptions& options) override {
    graph_ = &graph;
    stats_ = RunStats{};
    profile_ = options.profile;
    if (profile_) stats_.node_seconds.assign(graph.nodes().size(), 0.0);
    const auto wall_start = std::chrono::steady_clock::now();
    indices_.clear();
    heap_.clear();
    slab_.clear();
    pending_deliveries_.clear();
    free_.clear();
    for (const auto& n : graph.nodes()) indices_.emplace_back(n);
    checkKeyLimits(graph, indices_);
    arrival_ = 0;
    std::vector<int> sources;
    for (int i : graph.topologicalOrder()) {
      if (graph.nodes()[i].node->asSource()) sources.push_back(i);
    }
    bool first = true;
    startAll(graph);
    try {
      for (;;) {
        if (!stats_.interrupted && stopRequested()) {
          stats_.interrupted = true;  // stop reading sources, drain the rest
          sources.clear();
        }
        int src = -1;
        Timestamp src_t = std::numeric_limits<Timestamp>::max();
        for (int s : sources) {
          if (auto t = graph.nodes()[s].node->asSource()->nextTime(); t && *t < src_t) {
            src_t = *t;
            src = s;
          }
        }
        if (src >= 0 && (heap_.empty() || src_t <= keyTime(heap_.front().key))) {
          current_ = src;
          now_ = src_t;
          if (first) stats_.first_time = src_t, first = false;
          const auto t0 = profile_ ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
          graph.nodes()[src].node->asSource()->emitNext(*this);
          if (profile_) addBusy(src, t0);
          if (options.progress && (++ticks_ & 0x3ff) == 0) options.progress(now_);
          continue;
        }
        if (heap_.empty()) break;
        deliverTop();
      }
      for (int i : graph.topologicalOrder()) graph.nodes()[i].node->finish();
    } catch (...) {
      stopAll(graph);
      throw;
    }
    stopAll(graph);
    stats_.last_time = now_;
    stats_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return stats_;
  }

 private:
  // The delivery order (time, destination rank, destination input, arrival)
  // as one 128-bit key: the time (offset to unsigned) above rank (12 bits),
  // flat input (12 bits) and arrival number (40 bits). One comparison, no
  // branches; the limits are checked when a run starts, and arrival numbers
  // are renumbered (keeping their order) before they would overflow.
  using Key = unsigned __int128;
  static constexpr int kRankBits = 12, kInputBits = 12, kArrivalBits = 40;
  static constexpr std::uint64_t kArrivalLimit = std::uint64_t{1} << kArrivalBits;

 public:
  // `arrival_limit` below 2^40 only for tests of the renumbering.
  explicit DeterministicExecutor(std::uint64_t arrival_limit = kArrivalLimit)
      : arrival_limit_(std::min(arrival_limit, kArrivalLimit)) {}
  const std::uint64_t* renumberCounter() const { return &stats_renumbered_; }

 private:
  struct Pending {
    Key key;
    int node;
    int port;
    int channel;
    std::uint32_t slot;
  };
  static bool later(const Pending& a, const Pending& b) { return a.key > b.key; }
  static Key orderKey(Timestamp t, int rank, int input, std::uint64_t arrival) {
    const std::uint64_t time = static_cast<std::uint64_t>(t) ^ (std::uint64_t{1} << 63);  // order-preserving
    const std::uint64_t low = (static_cast<std::uint64_t>(rank) << (kInputBits + kArrivalBits)) |
                              (static_cast<std::uint64_t>(input) << kArrivalBits) | arrival;
    return (static_cast<Key>(time) << 64) | low;
  }
  static Timestamp keyTime(Key k) {
    return static_cast<Timestamp>(static_cast<std::uint64_t>(k >> 64) ^ (std::uint64_t{1} << 63));
  }
  // Arrival numbers 0.. again, in the pending order: sorted ascending, the
  // heap stays sorted (a valid heap for `later`) and every order between
  // pending messages, and with the ones still to come, is kept.
  void renumberArrivals() {
    std::sort(heap_.begin(), heap_.end(), [](const Pending& a, const Pending& b) { return a.key < b.key; });
    const Key arrival_mask = (Key{1} << kArrivalBits) - 1;
    std::uint64_t next = 0;
    for (Pending& p : heap_) p.key = (p.key & ~arrival_mask) | next++;
    arrival_ = next;
    ++stats_renumbered_;
  }
  static void checkKeyLimits(const Graph& graph, const std::vector<InputIndex>& indices) {
    for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
      if (graph.nodes()[i].rank >= (1 << kRankBits) || indices[i].total > (1 << kInputBits))
        throw RuntimeFault("node '" + graph.nodes()[i].spec.id +
                           "': the deterministic executor orders at most 4096 nodes with at most 4096 input "
                           "channels each (hint: the threaded executor has no such limit)");
    }
  }

  void deliverTop() {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Pending p = heap_.back();
    heap_.pop_back();
    current_ = p.node;
    now_ = keyTime(p.key);
    Input in{p.port, p.channel, slab_[p.slot]};
    NodeInstance& n = graph_->nodes()[p.node];
    handling_feedback_ = n.input_feedback[static_cast<std::size_t>(p.port)];
    const auto t0 = profile_ ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    n.node->process(in, *this);
    if (profile_) addBusy(p.node, t0);
    handling_feedback_ = false;
    if (--pending_deliveries_[p.slot] == 0) free_.push_back(p.slot);
    ++stats_.delivered;
  }

  // Time of node i's call since t0 (its emissions into the queue included).
  void addBusy(int i, std::chrono::steady_clock::time_point t0) {
    stats_.node_seconds[static_cast<std::size_t>(i)] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // One copy of the message, shared by every route it fans out to (the slot
  // is freed after its last delivery).
  void emit(int port, const Message& m, int channel) override {
    const NodeInstance& n = graph_->nodes()[current_];
    checkEmission(n, port, m, now_, handling_feedback_);
    ++stats_.emitted;
    const auto& routes = n.outputs[port];
    const bool by_channel = channel >= 0 && channel < static_cast<int>(routes.by_channel.size());
    const std::size_t fan_out =
        (by_channel ? routes.by_channel[channel].size() : 0) + routes.every_channel.size();
    if (fan_out == 0) return;
    const std::uint32_t slot = store(m, static_cast<std::uint32_t>(fan_out));
    if (by_channel) {
      for (const Route& r : routes.by_channel[channel]) enqueue(r, header(m).t, slot);
    }
    for (const Route& r : routes.every_channel) enqueue(r, header(m).t, slot);
  }

  std::uint32_t store(const Message& m, std::uint32_t deliveries) {
    std::uint32_t slot;
    if (free_.empty()) {
      slot = static_cast<std::uint32_t>(slab_.size());
      slab_.push_back(m);
      pending_deliveries_.push_back(deliveries);
    } else {
      slot = free_.back();
      free_.pop_back();
      slab_[slot] = m;
      pending_deliveries_[slot] = deliveries;
    }
    return slot;
  }

  void enqueue(const Route& r, Timestamp t, std::uint32_t slot) {
    if (arrival_ >= arrival_limit_) renumberArrivals();
    heap_.push_back(Pending{orderKey(t, graph_->nodes()[r.node].rank, indices_[r.node].flat(r.port, r.channel), arrival_++),
                            r.node, r.port, r.channel, slot});
    std::push_heap(heap_.begin(), heap_.end(), later);
  }

  Timestamp now() const override { return now_; }

  Graph* graph_ = nullptr;
  RunStats stats_;
  std::vector<InputIndex> indices_;
  std::vector<Pending> heap_;
  // A deque: a node's emissions may add slots while it still reads its
  // input from another slot (a vector could move it).
  std::deque<Message> slab_;
  std::vector<std::uint32_t> pending_deliveries_;  // per slot
  std::vector<std::uint32_t> free_;
  std::uint64_t arrival_ = 0;
  std::uint64_t arrival_limit_;
  std::uint64_t stats_renumbered_ = 0;
  std::uint64_t ticks_ = 0;
  int current_ = -1;
  bool handling_feedback_ = false;
  bool profile_ = false;
  Timestamp now_ = 0;
};

std::unique_ptr<Executor> makeDeterministicExecutor() { return std::make_unique<DeterministicExecutor>(); }

// For tests (declared there): renumbering once `arrival_limit` arrival
// numbers are used; *renumberings counts the renumberings of the runs.
std::unique_ptr<Executor> makeDeterministicExecutorForTest(std::uint64_t arrival_limit, const std::uint64_t** renumberings) {
  auto e = std::make_unique<DeterministicExecutor>(arrival_limit);
  if (renumberings) *renumberings = e->renumberCounter();
  return e;
}

}  // namespace imanav::detail

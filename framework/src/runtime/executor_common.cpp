#include "executor_common.hpp"

#include <atomic>
#include <mutex>

namespace imanav {

namespace {
std::atomic<bool> g_stop{false};
std::mutex g_schedule_mutex;
std::optional<RealtimeSchedule> g_schedule;
}  // namespace

std::optional<RealtimeSchedule> realtimeSchedule() {
  std::lock_guard lock(g_schedule_mutex);
  return g_schedule;
}
void setRealtimeSchedule(const RealtimeSchedule& s) {
  std::lock_guard lock(g_schedule_mutex);
  if (!g_schedule) g_schedule = s;
}
void clearRealtimeSchedule() {
  std::lock_guard lock(g_schedule_mutex);
  g_schedule.reset();
}

void requestStop() { g_stop.store(true); }
bool stopRequested() { return g_stop.load(std::memory_order_relaxed); }
void clearStopRequest() { g_stop.store(false); }

namespace detail {

void checkEmission(const NodeInstance& n, int port, const Message& m, Timestamp now, bool in_feedback) {
  if (in_feedback) {
    throw RuntimeFault("node '" + n.spec.id + "' emitted while handling a feedback input; a node may only emit while "
                       "handling its ordinary inputs (docs/architecture.md)");
  }
  if (port < 0 || port >= static_cast<int>(n.outputs.size())) {
    throw RuntimeFault("node '" + n.spec.id + "' emitted on output port #" + std::to_string(port) +
                       " but declares " + std::to_string(n.outputs.size()) + " outputs");
  }
  int index = 0;
  for (const auto& p : n.plugin->ports) {
    if (p.direction != PortDirection::Output) continue;
    if (index++ != port) continue;
    if (p.type != messageType(m)) {
      throw RuntimeFault("node '" + n.spec.id + "' emitted a " + std::string(messageTypeName(messageType(m))) +
                         " message on port '" + p.name + "' which carries " + std::string(messageTypeName(p.type)));
    }
  }
  if (header(m).t < now) {
    throw RuntimeFault("node '" + n.spec.id + "' emitted a message stamped " + std::to_string(toSeconds(header(m).t)) +
                       " s, before the time being processed (" + std::to_string(toSeconds(now)) + " s)");
  }
}

void startAll(Graph& g, const std::vector<bool>* local) {
  std::size_t started = 0;
  try {
    for (int i : g.topologicalOrder()) {
      if (!local || (*local)[static_cast<std::size_t>(i)]) g.nodes()[i].node->start();
      ++started;
    }
  } catch (...) {
    for (std::size_t k = 0; k < started; ++k) {
      const int i = g.topologicalOrder()[k];
      if (local && !(*local)[static_cast<std::size_t>(i)]) continue;
      try {
        g.nodes()[i].node->stop();
      } catch (...) {
      }
    }
    throw;
  }
}

void stopAll(Graph& g, const std::vector<bool>* local) noexcept {
  for (int i : g.topologicalOrder()) {
    if (local && !(*local)[static_cast<std::size_t>(i)]) continue;
    try {
      g.nodes()[i].node->stop();
    } catch (const std::exception& e) {
      g.nodes()[i].context.log->error("stop failed: {}", e.what());
    }
  }
}

}  // namespace detail
}  // namespace imanav

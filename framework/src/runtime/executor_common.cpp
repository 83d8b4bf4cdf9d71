#include "executor_common.hpp"

#include <atomic>

namespace imanav {

namespace {
std::atomic<bool> g_stop{false};
}

void requestStop() { g_stop.store(true); }
bool stopRequested() { return g_stop.load(std::memory_order_relaxed); }
void clearStopRequest() { g_stop.store(false); }

namespace detail {

void checkEmission(const NodeInstance& n, int port, const Message& m, Timestamp now) {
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

void startAll(Graph& g) {
  std::size_t started = 0;
  try {
    for (int i : g.topologicalOrder()) {
      g.nodes()[i].node->start();
      ++started;
    }
  } catch (...) {
    for (std::size_t k = 0; k < started; ++k) {
      try {
        g.nodes()[g.topologicalOrder()[k]].node->stop();
      } catch (...) {
      }
    }
    throw;
  }
}

void stopAll(Graph& g) noexcept {
  for (int i : g.topologicalOrder()) {
    try {
      g.nodes()[i].node->stop();
    } catch (const std::exception& e) {
      g.nodes()[i].context.log->error("stop failed: {}", e.what());
    }
  }
}

}  // namespace detail
}  // namespace imanav

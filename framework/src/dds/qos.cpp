#include "imanav/dds/qos.hpp"

#include <sstream>

namespace imanav::dds {

QosSpec QosSpec::replay() { return QosSpec{}; }

QosSpec QosSpec::realtime(int depth) {
  QosSpec q;
  q.reliability = Reliability::BestEffort;
  q.history = History::KeepLast;
  q.depth = depth;
  return q;
}

QosSpec QosSpec::ros2SensorData() { return realtime(5); }

QosSpec QosSpec::ros2Default() {
  QosSpec q;
  q.history = History::KeepLast;
  q.depth = 10;
  return q;
}

std::string_view reliabilityName(Reliability r) {
  return r == Reliability::Reliable ? "reliable" : "best_effort";
}

std::string_view historyName(History h) { return h == History::KeepAll ? "keep_all" : "keep_last"; }

std::string_view durabilityName(Durability d) {
  return d == Durability::Volatile ? "volatile" : "transient_local";
}

std::string QosSpec::describe() const {
  std::ostringstream s;
  s << reliabilityName(reliability) << ", " << historyName(history);
  if (history == History::KeepLast) s << ' ' << depth;
  s << ", " << durabilityName(durability);
  if (deadline_s > 0) s << ", deadline " << deadline_s << " s";
  if (liveliness_lease_s > 0) s << ", liveliness lease " << liveliness_lease_s << " s";
  return s.str();
}

}  // namespace imanav::dds

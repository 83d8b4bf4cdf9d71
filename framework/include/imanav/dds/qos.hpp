#pragma once
// Quality of service of one imanav stream over DDS, the same for its writer
// and its readers, with the two presets the runtime needs and a parser for
// the `qos` of a connection in the graph YAML.
//
//   replay:   reliable, keep_all, volatile. Nothing is lost; a slow reader
//             slows the writer down (dds_write blocks, up to 10 s).
//   realtime: best_effort, keep_last depth (default 1). A slow reader sees
//             only the newest samples; readers count the gaps.
//
// YAML (every key optional; a map starts from its `preset`, default replay):
//   qos: realtime
//   qos: {preset: realtime, depth: 4, deadline: "20 ms", liveliness_lease: "1 s"}
//   qos: {reliability: reliable, history: keep_last, depth: 100, durability: transient_local}
// Durations take a unit ("200 ms", "1 s"; a bare number is in seconds); 0
// means none.
#include <string>
#include <string_view>

#include "imanav/base/config_node.hpp"

namespace imanav::dds {

enum class Reliability { Reliable, BestEffort };
enum class History { KeepAll, KeepLast };
enum class Durability { Volatile, TransientLocal };

struct QosSpec {
  Reliability reliability = Reliability::Reliable;
  History history = History::KeepAll;
  int depth = 1;                    // samples kept per writer, keep_last only
  Durability durability = Durability::Volatile;
  double deadline_s = 0;            // longest expected period between samples of a writer; 0: none
  double liveliness_lease_s = 0;    // a writer silent (or dead) this long is lost; 0: none

  static QosSpec replay();
  static QosSpec realtime(int depth = 1);
  // ROS 2's profiles (rmw_qos_profile_sensor_data, rmw_qos_profile_default;
  // docs/ros2.md): best_effort, keep_last 5, volatile for sensor streams;
  // reliable, keep_last 10, volatile otherwise.
  static QosSpec ros2SensorData();
  static QosSpec ros2Default();

  // "reliable, keep_last 4, volatile, deadline 0.02 s, liveliness lease 1 s"
  std::string describe() const;

  friend bool operator==(const QosSpec&, const QosSpec&) = default;
};

std::string_view reliabilityName(Reliability r);  // "reliable", "best_effort"
std::string_view historyName(History h);          // "keep_all", "keep_last"
std::string_view durabilityName(Durability d);    // "volatile", "transient_local"

inline constexpr int kMaxQosDepth = 1'000'000;
inline constexpr double kMaxQosDuration = 86'400.0;  // s

// Parses a `qos` node (a preset name or a map, see above). Every problem is
// added to `issues` with its file:line:column and a hint; `owner` names the
// connection in the messages ("qos of sim.imu -> ins_0.imu").
QosSpec parseQos(const ConfigNode& node, const std::string& owner, IssueList& issues);

// Same, throwing ConfigError with every problem found.
QosSpec parseQos(const ConfigNode& node, const std::string& owner = "qos");

}  // namespace imanav::dds

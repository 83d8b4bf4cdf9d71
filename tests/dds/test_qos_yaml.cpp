// QosSpec presets and the `qos` YAML of a connection.
#include <catch2/catch.hpp>

#include "imanav/dds/qos.hpp"

using namespace imanav;
using namespace imanav::dds;

namespace {
QosSpec parse(const std::string& yaml) {
  auto doc = ConfigNode::loadString(yaml, "graph.yaml");
  return parseQos(*doc->get("qos"), "qos of sim.imu -> ins.imu");
}

// The text of the ConfigError that parsing `yaml` throws.
std::string errorOf(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("qos presets", "[dds][qos]") {
  const QosSpec replay = QosSpec::replay();
  CHECK(replay.reliability == Reliability::Reliable);
  CHECK(replay.history == History::KeepAll);
  CHECK(replay.durability == Durability::Volatile);
  CHECK(replay.describe() == "reliable, keep_all, volatile");
  const QosSpec rt = QosSpec::realtime(4);
  CHECK(rt.reliability == Reliability::BestEffort);
  CHECK(rt.history == History::KeepLast);
  CHECK(rt.depth == 4);
  CHECK(QosSpec::realtime().depth == 1);
}

TEST_CASE("qos from YAML: presets and keys", "[dds][qos]") {
  CHECK(parse("qos: replay") == QosSpec::replay());
  CHECK(parse("qos: realtime") == QosSpec::realtime());
  const QosSpec q = parse(
      "qos: {preset: realtime, depth: 4, deadline: \"200 ms\", liveliness_lease: 1.5, durability: transient_local}");
  CHECK(q.reliability == Reliability::BestEffort);
  CHECK(q.history == History::KeepLast);
  CHECK(q.depth == 4);
  CHECK(q.durability == Durability::TransientLocal);
  CHECK(q.deadline_s == Approx(0.2));
  CHECK(q.liveliness_lease_s == 1.5);
  CHECK(q.describe() == "best_effort, keep_last 4, transient_local, deadline 0.2 s, liveliness lease 1.5 s");
  const QosSpec r = parse("qos:\n  reliability: reliable\n  history: keep_last\n  depth: 100\n  deadline: none\n");
  CHECK(r.reliability == Reliability::Reliable);
  CHECK(r.depth == 100);
  CHECK(r.deadline_s == 0);
}

TEST_CASE("qos YAML errors carry file:line:column and a hint", "[dds][qos]") {
  const std::string unknown_preset = errorOf("qos: realtme");
  CHECK_THAT(unknown_preset, Catch::Contains("graph.yaml:1:6: error:"));
  CHECK_THAT(unknown_preset, Catch::Contains("did you mean 'realtime'?"));

  const std::string bad_reliability = errorOf("qos:\n  reliability: reliabel\n");
  CHECK_THAT(bad_reliability, Catch::Contains("graph.yaml:2:16: error: qos of sim.imu -> ins.imu: reliability"));
  CHECK_THAT(bad_reliability, Catch::Contains("did you mean 'reliable'?"));

  const std::string unknown_key = errorOf("qos: {histroy: keep_last}");
  CHECK_THAT(unknown_key, Catch::Contains("graph.yaml:1:7: error:"));
  CHECK_THAT(unknown_key, Catch::Contains("unknown key 'histroy'"));
  CHECK_THAT(unknown_key, Catch::Contains("did you mean 'history'?"));

  const std::string bad_depth = errorOf("qos: {history: keep_last, depth: 0}");
  CHECK_THAT(bad_depth, Catch::Contains("graph.yaml:1:34: error:"));
  CHECK_THAT(bad_depth, Catch::Contains("depth must be an integer in [1, 1000000], got '0'"));
  CHECK_THAT(errorOf("qos: {history: keep_last, depth: 2.5}"), Catch::Contains("got '2.5'"));

  const std::string depth_keep_all = errorOf("qos: {depth: 5}");
  CHECK_THAT(depth_keep_all, Catch::Contains("depth is given but history is keep_all"));
  CHECK_THAT(depth_keep_all, Catch::Contains("hint: depth only applies to history: keep_last"));

  const std::string bad_unit = errorOf("qos: {deadline: \"20 m\"}");
  CHECK_THAT(bad_unit,
             Catch::Contains("graph.yaml:1:17: error: qos of sim.imu -> ins.imu: deadline: cannot read '20 m'"));
  CHECK_THAT(errorOf("qos: {liveliness_lease: -1}"), Catch::Contains("liveliness_lease is out of range"));
  CHECK_THAT(errorOf("qos: [reliable]"), Catch::Contains("must be a preset name or a map, got a list"));

  const std::string two = errorOf("qos: {reliability: fast, durability: forever}");
  CHECK_THAT(two, Catch::Contains("reliability must be one of"));
  CHECK_THAT(two, Catch::Contains("durability must be one of"));
}

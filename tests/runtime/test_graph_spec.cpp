#include <catch2/catch.hpp>

#include "imanav/runtime/graph_spec.hpp"
#include "runtime_fixtures.hpp"

using namespace imanav;
using imanav::test::freshDir;
using imanav::test::writeFile;

namespace {
const char* kReplicated = R"(graph: replicated
vars:
  imus: 5
nodes:
  src:
    plugin: test_ticker
    params: {channels: "${imus}", count: 20}
  mix_{i}:
    plugin: test_mixer
    count: ${imus - 1}
    params: {gain: "{1 / (i + 2)}"}
  rec:
    plugin: test_recorder
connections:
  - src.imu[{i+1}] -> mix_{i}.imu
  - src.gnss -> mix_{i}.gnss
  - mix_{i}.nav -> rec.nav
)";
}

TEST_CASE("expressions evaluate with variables and precedence", "[graph]") {
  std::map<std::string, double> v{{"imus", 5}, {"i", 2}};
  CHECK(evaluateExpression("imus - 1", v) == 4);
  CHECK(evaluateExpression("2 + 3 * (i + 1)", v) == 11);
  CHECK(evaluateExpression("-i % 3 + 7 / 2", v) == Approx(-2 + 3.5));
  CHECK_THROWS_WITH(evaluateExpression("imus + nope", v), Catch::Contains("unknown variable 'nope'"));
  CHECK_THROWS_WITH(evaluateExpression("1 / (i - 2)", v), Catch::Contains("division by zero"));
  CHECK_THROWS_WITH(evaluateExpression("(1 + 2", v), Catch::Contains("missing ')'"));
  CHECK_THROWS_WITH(evaluateExpression("1e999 + i", v), Catch::Contains("number out of the double range"));
  const std::string deep = std::string(40000, '(') + "1" + std::string(40000, ')');
  CHECK_THROWS_WITH(evaluateExpression(deep, v), Catch::Contains("nested deeper than 200 levels"));
  const std::string fine = std::string(150, '(') + "i" + std::string(150, ')');
  CHECK(evaluateExpression(fine, v) == 2);
}

TEST_CASE("a replicated node expands with its index; one var sets the IMU count", "[graph][replication]") {
  const auto dir = freshDir("repl");
  const auto file = writeFile(dir / "g.yaml", kReplicated);
  const GraphSpec spec = loadGraphSpec(file);
  REQUIRE(spec.nodes.size() == 1 + 4 + 1);
  CHECK(spec.nodes[1].id == "mix_0");
  CHECK(spec.nodes[4].id == "mix_3");
  CHECK(spec.nodes[4].replica == 3);
  CHECK(spec.nodes[4].params->get("gain")->scalar() == "0.20000000000000001");
  REQUIRE(spec.connections.size() == 3 * 4);
  CHECK(spec.connections[0].from.str() == "src.imu[1]");
  CHECK(spec.connections[0].to.str() == "mix_0.imu");
  CHECK(spec.connections[3].from.str() == "src.imu[4]");
  CHECK(spec.connections[3].to.str() == "mix_3.imu");

  const GraphSpec big = loadGraphSpec(file, {"vars.imus=32"});
  CHECK(big.nodes.size() == 1 + 31 + 1);
  CHECK(big.connections.size() == 3 * 31);
  CHECK(big.nodes[0].params->get("channels")->scalar() == "32");

  PluginRegistry registry;
  imanav::test::loadTestPlugins(registry);
  auto graph = Graph::build(big, registry);
  CHECK(graph->nodes().size() == 33);
  const int rec = graph->findNode("rec");
  CHECK(graph->nodes()[rec].input_channels[0] == 31);
}

TEST_CASE("includes merge maps and the including file wins; --set overrides both", "[graph]") {
  const auto dir = freshDir("include");
  writeFile(dir / "base.yaml", kReplicated);
  const auto file = writeFile(dir / "over.yaml", R"(include: base.yaml
graph: overridden
nodes:
  src:
    params: {count: 7}
)");
  const GraphSpec spec = loadGraphSpec(file, {"nodes.src.params.seed=42", "nodes.rec.log_level=debug"});
  CHECK(spec.name == "overridden");
  REQUIRE(spec.nodes.size() == 6);
  CHECK(spec.nodes[0].plugin == "test_ticker");
  CHECK(spec.nodes[0].params->get("count")->scalar() == "7");
  CHECK(spec.nodes[0].params->get("seed")->scalar() == "42");
  CHECK(spec.nodes[0].params->get("channels")->scalar() == "5");
  CHECK(spec.nodes.back().log_level == "debug");
  // The overridden value remembers where it came from.
  CHECK_THAT(spec.nodes[0].params->get("count")->location().str(), Catch::Contains("over.yaml:5:"));
}

TEST_CASE("connections of included files add up, included ones first", "[graph]") {
  const auto dir = freshDir("include-conn");
  writeFile(dir / "base.yaml", kReplicated);
  const auto file = writeFile(dir / "more.yaml", R"(include: base.yaml
graph: more
nodes:
  rec2: {plugin: test_recorder}
connections:
  - mix_{i}.nav -> rec2.nav
)");
  const GraphSpec spec = loadGraphSpec(file);
  REQUIRE(spec.connections.size() == 3 * 4 + 4);
  CHECK(spec.connections[0].from.str() == "src.imu[1]");
  CHECK(spec.connections[12].to.str() == "rec2.nav");
  CHECK(spec.connections[15].from.str() == "mix_3.nav");
}

TEST_CASE("a graph file of comments only is refused at its first line", "[graph]") {
  const auto dir = freshDir("comments-only");
  const auto file = writeFile(dir / "g.yaml", "# a graph cut short\n# before its keys\n");
  CHECK_THROWS_WITH(loadGraphSpec(file), Catch::Contains("g.yaml:1:1: error: the graph has no `nodes:` section"));
}

TEST_CASE("an include of a device or a folder is refused at the include entry", "[graph]") {
  const auto dir = freshDir("include-special");
  for (const char* target : {"/dev/zero", "''", "/"}) {
    const auto file = writeFile(dir / "g.yaml", std::string("graph: g\ninclude: ") + target + "\nnodes: {}\n");
    INFO(target);
    CHECK_THROWS_WITH(loadGraphSpec(file), Catch::Contains("g.yaml:2:10: error: included") &&
                                                Catch::Contains("is not a regular file"));
  }
}

TEST_CASE("an override with a bad value is reported at the command line", "[graph]") {
  const auto dir = freshDir("override");
  const auto file = writeFile(dir / "g.yaml", kReplicated);
  PluginRegistry registry;
  imanav::test::loadTestPlugins(registry);
  try {
    auto spec = loadGraphSpec(file, {"nodes.src.params.channels=many"});
    Graph::build(spec, registry);
    FAIL("accepted a bad override");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("<command line --set #1") && Catch::Contains("expects an integer"));
  }
  CHECK_THROWS_WITH(loadGraphSpec(file, {"novalue"}), Catch::Contains("KEY.PATH=VALUE"));
}

TEST_CASE("parameters accept units and are converted to SI once", "[graph][params]") {
  ParamSchema s;
  s.real("rate").si("rad/s").def(0.0).in(0, 1).help("a rate");
  s.integer("n").def(std::int64_t{3}).in(1, 10);
  s.flag("on").def(false);
  s.reals("lever").si("m");
  s.text("mode").def("a").oneOf({"a", "b"});
  auto params = ConfigNode::loadString("rate: 10 deg/s\nn: 4\non: yes\nlever: [1 cm, 2, 3 mm]\nmode: b\n", "p.yaml");
  IssueList issues;
  ParamSet p = validateParams(s, params, {}, "node", issues);
  REQUIRE(issues.empty());
  CHECK(p.real("rate") == Approx(10 * M_PI / 180));
  CHECK(p.integer("n") == 4);
  CHECK(p.flag("on"));
  CHECK(p.reals("lever") == std::vector<double>{0.01, 2, 0.003});
  CHECK(p.text("mode") == "b");
  CHECK_FALSE(p.has("nothing"));

  auto bad = ConfigNode::loadString("rate: 100 deg/s\nn: 4.5\non: maybe\nlever: 3\nmode: c\nextra: 1\n", "bad.yaml");
  IssueList problems;
  validateParams(s, bad, {}, "node", problems);
  REQUIRE(problems.issues().size() == 6);
  CHECK_THAT(problems.issues()[0].format(), Catch::Contains("bad.yaml:1:7") && Catch::Contains("out of range"));
  CHECK_THAT(problems.issues()[1].format(), Catch::Contains("bad.yaml:2:4") && Catch::Contains("expects an integer"));
  CHECK_THAT(problems.issues()[2].format(), Catch::Contains("true or false"));
  CHECK_THAT(problems.issues()[3].format(), Catch::Contains("list of numbers"));
  CHECK_THAT(problems.issues()[4].format(), Catch::Contains("no choice 'c'"));
  CHECK_THAT(problems.issues()[5].format(), Catch::Contains("bad.yaml:6:1") && Catch::Contains("unknown parameter 'extra'"));
  ParamSchema needs;
  needs.text("path").req().help("where the data is");
  IssueList missing;
  validateParams(needs, ConfigNode::loadString("{}", "m.yaml"), SourceLocation{std::make_shared<const std::string>("g.yaml"), 4, 3},
                 "node 'replay'", missing);
  REQUIRE(missing.issues().size() == 1);
  CHECK_THAT(missing.issues()[0].format(), Catch::Contains("missing required parameter 'path'") && Catch::Contains("hint: add `path: <string>`"));

  auto wrong_unit = ConfigNode::loadString("rate: 3 m/s\n", "u.yaml");
  IssueList unit_issues;
  validateParams(s, wrong_unit, {}, "node", unit_issues);
  REQUIRE(unit_issues.issues().size() == 1);
  CHECK_THAT(unit_issues.issues()[0].format(), Catch::Contains("u.yaml:1:7") && Catch::Contains("rad/s"));
}

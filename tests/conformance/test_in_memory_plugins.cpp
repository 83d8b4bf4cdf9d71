// checkPlugin on descriptors built in the test: parameters from a params
// file, plugins that need parameters, nodes that throw, sinks whose files differ.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "conformance_fixtures.hpp"

using namespace imanav;
using namespace imanav::conformance;
using namespace imanav::conformance::test;

namespace {

// A source of `count` IMU epochs at 100 Hz; `count` is required.
class Counter final : public SourceNode {
 public:
  void configure(NodeContext& ctx) override { count_ = ctx.params.integer("count"); }
  std::optional<Timestamp> nextTime() override {
    if (k_ >= count_) return std::nullopt;
    return k_ * 10'000'000;
  }
  void emitNext(Output& out) override {
    ImuSample s;
    s.header = {k_ * 10'000'000, static_cast<std::uint64_t>(k_)};
    out.emit(0, s);
    ++k_;
  }

 private:
  std::int64_t count_ = 0, k_ = 0;
};

PluginDescriptor counterSource() {
  PluginDescriptor d;
  d.name = std::string("counter");
  d.kind = PluginKind::Source;
  d.version = "1.0";
  d.summary = "counts";
  d.params.integer("count").req().in(0, 1000).help("epochs");
  d.ports = {PortSpec::output("imu", MessageType::Imu, "samples")};
  d.create_node = [] { return std::make_unique<Counter>(); };
  return d;
}

// Writes `yaml` to a file of its own (ctest runs test cases in parallel).
ConformanceOptions withParams(const std::string& yaml) {
  static int counter = 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("imanav_conformance_params_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + ".yaml");
  std::ofstream(path) << yaml;
  ConformanceOptions o = quick();
  loadParamsFile(path.string(), o);
  std::filesystem::remove(path);
  return o;
}

// A sink that writes its own output path and what it got, plus optionally a
// per-process counter, into a file.
std::atomic<int> g_runs{0};
class Writer final : public Node {
 public:
  void configure(NodeContext& ctx) override { path_ = ctx.output_dir + "/out.txt"; }
  void process(const Input& in, Output&) override { ++n_; }
  void finish() override { std::ofstream(path_) << path_ << " " << n_ << " " << (stamp_ ? g_runs++ : 0) << "\n"; }
  bool stamp_ = false;

 private:
  std::string path_;
  long n_ = 0;
};

PluginDescriptor writerSink(bool stamp) {
  PluginDescriptor d;
  d.name = std::string(stamp ? "stamping_writer" : "writer");
  d.kind = PluginKind::Sink;
  d.version = "1.0";
  d.summary = "writes a file";
  d.ports = {PortSpec::inputs("nav", MessageType::Nav, "solutions")};
  d.create_node = [stamp] {
    auto w = std::make_unique<Writer>();
    w->stamp_ = stamp;
    return w;
  };
  return d;
}

}  // namespace

TEST_CASE("a plugin needing parameters is skipped, or fails with --strict") {
  auto lines = checkPlugin(counterSource(), nullptr, quick());
  INFO(report(lines));
  const CheckLine* skip = findLine(lines, "needs_params");
  REQUIRE(skip);
  CHECK(skip->skipped);
  CHECK(skip->pass);
  CHECK_THAT(skip->detail, Catch::Contains("skipped: needs params (give --params FILE)"));
  CHECK_THAT(formatLine(*skip), Catch::StartsWith("SKIP counter needs_params"));
  CHECK(tally(lines).skipped == 1);
  CHECK(tally(lines).failed == 0);
  ConformanceOptions strict = quick();
  strict.strict = true;
  lines = checkPlugin(counterSource(), nullptr, strict);
  CHECK_FALSE(findLine(lines, "needs_params")->pass);
  CHECK(tally(lines).failed == 1);
}

TEST_CASE("parameters from the params file are used and probes lie over them") {
  const auto lines = checkPlugin(counterSource(), nullptr, withParams("counter: {count: 7}\nother: {x: 1}\n"));
  INFO(report(lines));
  CHECK(failed(lines).empty());
  CHECK_THAT(findLine(lines, "end_of_stream")->detail, Catch::Contains("end of data after 7 epochs"));
  CHECK(findLine(lines, "params_out_of_range_refused")->bound == "= 0 of 2");
}

TEST_CASE("params that do not validate fail with the validation message") {
  const auto lines = checkPlugin(counterSource(), nullptr, withParams("counter: {count: 5000}\n"));
  const CheckLine* l = findLine(lines, "params_given_valid");
  REQUIRE(l);
  CHECK_FALSE(l->pass);
  CHECK_THAT(l->detail, Catch::Contains("out of range"));
}

TEST_CASE("a params file that is not a map of maps is a configuration error") {
  CHECK_THROWS_AS(withParams("- a\n- b\n"), ConfigError);
  CHECK_THROWS_AS(withParams("counter: 3\n"), ConfigError);
}

TEST_CASE("a node that throws in configure fails configures_and_runs only") {
  PluginDescriptor d = counterSource();
  d.params = ParamSchema{};
  d.create_node = []() -> std::unique_ptr<Node> {
    struct Throwing final : SourceNode {
      void configure(NodeContext&) override { throw std::runtime_error("no device"); }
      std::optional<Timestamp> nextTime() override { return std::nullopt; }
      void emitNext(Output&) override {}
    };
    return std::make_unique<Throwing>();
  };
  const auto lines = checkPlugin(d, nullptr, quick());
  INFO(report(lines));
  CHECK(failed(lines) == std::vector<std::string>{"configures_and_runs"});
  CHECK_THAT(findLine(lines, "configures_and_runs")->detail, Catch::Contains("configure: no device"));
}

TEST_CASE("a sink's files are compared between the two runs, written to the same path") {
  auto lines = checkPlugin(writerSink(false), nullptr, quick());
  INFO(report(lines));
  CHECK(failed(lines).empty());
  CHECK_THAT(findLine(lines, "deterministic")->detail, Catch::Contains("1 files"));
  lines = checkPlugin(writerSink(true), nullptr, quick());
  CHECK(failed(lines) == std::vector<std::string>{"deterministic"});
  CHECK_THAT(findLine(lines, "deterministic")->detail, Catch::Contains("files written differ"));
}

TEST_CASE("result lines print the measured number and the bound") {
  CheckLine l;
  l.plugin = "ukf";
  l.check = "linear_gaussian_equals_kf";
  l.pass = true;
  l.measured = 2.8e-14;
  l.measure = "max|dx|";
  l.bound = "<= 1e-09";
  CHECK(formatLine(l) == "PASS ukf linear_gaussian_equals_kf  max|dx|=2.8e-14 (<= 1e-09)");
  l.pass = false;
  l.detail = "why";
  CHECK(formatLine(l) == "FAIL ukf linear_gaussian_equals_kf  max|dx|=2.8e-14 (<= 1e-09)  why");
  CHECK(formatTally({3, 1, 0}) == "3 passed, 1 failed");
  CHECK(formatTally({3, 0, 2}) == "3 passed, 0 failed, 2 skipped");
}

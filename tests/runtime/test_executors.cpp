#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "runtime_fixtures.hpp"

namespace imanav::detail {
// framework/src/runtime/executor_deterministic.cpp (not a public API).
std::unique_ptr<Executor> makeDeterministicExecutorForTest(std::uint64_t arrival_limit, const std::uint64_t** renumberings);
}  // namespace imanav::detail

using namespace imanav;
using imanav::test::freshDir;
using imanav::test::readFile;
using imanav::test::runGraphFile;
using imanav::test::writeFile;

namespace {

// A diamond with fan-in and simultaneous messages on several inputs, so any
// difference in delivery order changes the recorded numbers.
const char* kDiamond = R"(graph: diamond
vars: {imus: 4}
executor: {type: deterministic, queue_capacity: 1024}
nodes:
  src: {plugin: test_ticker, params: {channels: "${imus}", count: 500, gnss_every: 7, seed: 3}}
  a_{i}: {plugin: test_mixer, count: "${imus}", params: {gain: 0.7}}
  join: {plugin: test_mixer, params: {gain: 0.95}}
  rec: {plugin: test_recorder}
connections:
  - src.imu[{i}] -> a_{i}.imu
  - src.gnss -> a_{i}.gnss
  - a_{i}.nav -> join.nav
  - src.gnss -> join.gnss
  - src.imu -> join.imu
  - join.nav -> rec.nav
  - a_{i}.nav -> rec.nav
)";

// The diamond with a loop closed through feedback inputs: join's mix flows
// back into every a_i (and into join itself, from the recorder's side).
const char* kLoop = R"(graph: loop
vars: {imus: 3}
executor: {type: deterministic, queue_capacity: 1024}
nodes:
  src: {plugin: test_ticker, params: {channels: "${imus}", count: 300, gnss_every: 5, seed: 4}}
  a_{i}: {plugin: test_mixer, count: "${imus}", params: {gain: 0.7}}
  join: {plugin: test_mixer, params: {gain: 0.95}}
  rec: {plugin: test_recorder}
connections:
  - src.imu[{i}] -> a_{i}.imu
  - a_{i}.nav -> join.nav
  - src.gnss -> join.gnss
  - join.nav -> a_{i}.feedback
  - join.nav -> rec.nav
  - a_{i}.nav -> rec.nav
)";

// The loop with every node also reading the source's other stream: with
// queues of two, each mixer's output queue and the join's feedback queues
// fill at once, and the loop moves on only because a feedback input is
// taken while the consumer's own outputs are full (it cannot emit).
const char* kWideLoop = R"(graph: wide-loop
vars: {imus: 3}
executor: {type: deterministic, queue_capacity: 1024}
nodes:
  src: {plugin: test_ticker, params: {channels: "${imus}", count: 400, gnss_every: 7, seed: 3}}
  a_{i}: {plugin: test_mixer, count: "${imus}", params: {gain: 0.7}}
  join: {plugin: test_mixer, params: {gain: 0.95}}
  rec: {plugin: test_recorder}
connections:
  - src.imu[{i}] -> a_{i}.imu
  - src.gnss -> a_{i}.gnss
  - a_{i}.nav -> join.nav
  - src.gnss -> join.gnss
  - src.imu -> join.imu
  - join.nav -> a_{i}.feedback
  - join.nav -> rec.nav
  - a_{i}.nav -> rec.nav
)";

// The loop closed through an output that answers the GNSS input (as the
// paper graph's layer-3 feedback): the mixers run ahead between fixes.
const char* kAnswerLoop = R"(graph: answer-loop
vars: {imus: 3}
executor: {type: deterministic, queue_capacity: 1024}
nodes:
  src: {plugin: test_ticker, params: {channels: "${imus}", count: 400, gnss_every: 9, seed: 5}}
  a_{i}: {plugin: test_mixer, count: "${imus}", params: {gain: 0.7}}
  join: {plugin: test_mixer, params: {gain: 0.95}}
  rec: {plugin: test_recorder}
connections:
  - src.imu[{i}] -> a_{i}.imu
  - a_{i}.nav -> join.nav
  - src.gnss -> join.gnss
  - join.fix -> a_{i}.feedback
  - join.fix -> rec.nav
  - join.nav -> rec.nav
  - a_{i}.nav -> rec.nav
)";

std::string runAndRead(const std::string& file, const std::vector<std::string>& sets, RunStats* stats = nullptr) {
  const auto out = freshDir("out");
  const RunStats s = runGraphFile(file, out.string(), sets);
  if (stats) *stats = s;
  return readFile(out / "rec.txt");
}

}  // namespace

TEST_CASE("the deterministic executor is bit-identical run to run", "[executor][determinism]") {
  const auto file = writeFile(freshDir("det") / "g.yaml", kDiamond);
  RunStats stats;
  const std::string a = runAndRead(file, {}, &stats);
  const std::string b = runAndRead(file, {});
  REQUIRE(!a.empty());
  CHECK(a == b);
  // Each a_i mixes its 500 IMU samples and 72 fixes; join mixes those, the
  // fixes and all 4 x 500 IMU samples; rec records a_i and join.
  const auto lines = std::count(a.begin(), a.end(), '\n');
  CHECK(lines == 4 * (500 + 72) + (4 * (500 + 72) + 72 + 4 * 500));
  CHECK(stats.dropped == 0);
  CHECK(stats.first_time == 0);
  CHECK(stats.last_time == 499LL * 10'000'000);
}

TEST_CASE("renumbering the arrival numbers keeps the delivery order", "[executor][determinism]") {
  // The deterministic executor orders by (time, rank, input, arrival) with
  // 40-bit arrival numbers, renumbered before they overflow; here after every
  // few messages, on graphs with simultaneous messages on one input.
  for (const char* text : {kDiamond, kLoop}) {
    const auto file = writeFile(freshDir("renumber") / "g.yaml", text);
    const std::string reference = runAndRead(file, {});
    REQUIRE(!reference.empty());
    for (const std::uint64_t limit : {1, 3, 64}) {
      INFO("arrival limit " << limit);
      PluginRegistry registry;
      test::loadTestPlugins(registry);
      const GraphSpec spec = loadGraphSpec(file, {});
      const auto out = freshDir("renumbered");
      auto graph = Graph::build(spec, registry, BuildOptions{out.string(), "warn"});
      const std::uint64_t* renumberings = nullptr;
      auto executor = detail::makeDeterministicExecutorForTest(limit, &renumberings);
      executor->run(*graph);
      graph.reset();  // nodes flush their files
      CHECK(*renumberings > 0);
      CHECK(readFile(out / "rec.txt") == reference);
    }
  }
}

TEST_CASE("the threaded executor gives the same output as the deterministic one", "[executor][determinism]") {
  const auto file = writeFile(freshDir("thr") / "g.yaml", kDiamond);
  const std::string reference = runAndRead(file, {});
  for (const char* capacity : {"2", "3", "17", "1024"}) {
    INFO("queue capacity " << capacity);
    RunStats stats;
    const std::string threaded =
        runAndRead(file, {"executor.type=threaded", std::string("executor.queue_capacity=") + capacity}, &stats);
    CHECK(threaded == reference);
    CHECK(stats.dropped == 0);
  }
}

// Thread layouts (`thread:`) of the diamond and the loop: the default (the
// source on its own thread, the rest on "main"), everything on one thread,
// a thread per node, and the replicas spread over two threads.
const std::vector<std::vector<std::string>> kLayouts = {
    {},
    {"nodes.src.thread=main"},
    {"nodes.src.thread=src", "nodes.a_{i}.thread=a_{i}", "nodes.join.thread=join", "nodes.rec.thread=rec"},
    {"nodes.a_{i}.thread=half_{i % 2}", "nodes.rec.thread=half_1"},
};

TEST_CASE("every thread layout gives the deterministic executor's output", "[executor][determinism][threads]") {
  for (const char* text : {kDiamond, kLoop, kWideLoop, kAnswerLoop}) {
    const auto file = writeFile(freshDir("layout") / "g.yaml", text);
    const std::string reference = runAndRead(file, {});
    REQUIRE(!reference.empty());
    for (std::size_t l = 0; l < kLayouts.size(); ++l) {
      for (const char* capacity : {"2", "1024"}) {
        INFO("layout " << l << ", queue capacity " << capacity);
        std::vector<std::string> sets = kLayouts[l];
        sets.push_back("executor.type=threaded");
        sets.push_back(std::string("executor.queue_capacity=") + capacity);
        RunStats stats;
        CHECK(runAndRead(file, sets, &stats) == reference);
        CHECK(stats.dropped == 0);
      }
    }
  }
}

TEST_CASE("a different seed changes the output (the comparison can fail)", "[executor][determinism]") {
  const auto file = writeFile(freshDir("seed") / "g.yaml", kDiamond);
  CHECK(runAndRead(file, {}) != runAndRead(file, {"nodes.src.params.seed=4"}));
}

TEST_CASE("bounded queues in replay never drop: a slow consumer slows the producer", "[executor][queues]") {
  const auto file = writeFile(freshDir("slow") / "g.yaml", R"(graph: slow
executor: {type: threaded, queue_capacity: 2}
nodes:
  src: {plugin: test_ticker, params: {channels: 1, count: 200, gnss_every: 0}}
  mix: {plugin: test_mixer}
  rec: {plugin: test_recorder, params: {delay: 0.0005}}
connections:
  - src.imu[0] -> mix.imu
  - mix.nav -> rec.nav
)");
  RunStats stats;
  const std::string out = runAndRead(file, {}, &stats);
  CHECK(std::count(out.begin(), out.end(), '\n') == 200);
  CHECK(stats.dropped == 0);
}

TEST_CASE("real-time overflow policy drop_oldest counts what it drops", "[executor][queues]") {
  const auto file = writeFile(freshDir("drop") / "g.yaml", R"(graph: drop
executor: {type: threaded, queue_capacity: 4, overflow: drop_oldest, realtime: true, speed: 1000}
nodes:
  src: {plugin: test_ticker, params: {channels: 1, count: 300, rate_hz: 100, gnss_every: 0}}
  mix: {plugin: test_mixer}
  rec: {plugin: test_recorder, params: {delay: 0.002}}
connections:
  - src.imu[0] -> mix.imu
  - mix.nav -> rec.nav
)");
  RunStats stats;
  const std::string out = runAndRead(file, {}, &stats);
  const auto received = std::count(out.begin(), out.end(), '\n');
  CHECK(stats.dropped > 0);
  CHECK(received + static_cast<long>(stats.dropped) == 300);
}

TEST_CASE("a stop request ends the run cleanly and files are complete", "[executor]") {
  const auto file = writeFile(freshDir("stop") / "g.yaml", R"(graph: stop
nodes:
  src: {plugin: test_ticker, params: {channels: 1, count: 1000000000, gnss_every: 0}}
  mix: {plugin: test_mixer}
  rec: {plugin: test_recorder}
connections:
  - src.imu[0] -> mix.imu
  - mix.nav -> rec.nav
)");
  for (const char* type : {"deterministic", "threaded"}) {
    INFO(type);
    const auto out = freshDir("stopout");
    PluginRegistry registry;
    imanav::test::loadTestPlugins(registry);
    const GraphSpec spec = loadGraphSpec(file, {std::string("executor.type=") + type});
    auto graph = Graph::build(spec, registry, BuildOptions{out.string(), "warn"});
    clearStopRequest();
    std::thread stopper([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      requestStop();
    });
    const RunStats stats = makeExecutor(spec.executor)->run(*graph);
    stopper.join();
    clearStopRequest();
    CHECK(stats.interrupted);
    const std::string text = readFile(out / "rec.txt");
    REQUIRE(!text.empty());
    CHECK(text.back() == '\n');
    CHECK(static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n')) * 2 == stats.delivered);
  }
}

TEST_CASE("a loop closed through feedback inputs runs, in the same order on both executors", "[executor][feedback]") {
  const auto file = writeFile(freshDir("loop") / "g.yaml", kLoop);
  const std::string reference = runAndRead(file, {});
  REQUIRE(!reference.empty());
  CHECK(runAndRead(file, {}) == reference);
  // The feedback changes the a_i mixes: without the loop the output differs.
  const auto open = writeFile(freshDir("open") / "g.yaml",
                              std::string(kLoop).replace(std::string(kLoop).find("  - join.nav -> a_{i}.feedback\n"),
                                                         std::string("  - join.nav -> a_{i}.feedback\n").size(), ""));
  CHECK(runAndRead(open, {}) != reference);
  for (const char* capacity : {"2", "5", "1024"}) {
    INFO("queue capacity " << capacity);
    CHECK(runAndRead(file, {"executor.type=threaded", std::string("executor.queue_capacity=") + capacity}) == reference);
  }
}

TEST_CASE("an answer emitted while the node said it owed none is a runtime fault", "[executor][answers]") {
  const auto file = writeFile(freshDir("answer") / "g.yaml", kAnswerLoop);
  try {
    runAndRead(file, {"executor.type=threaded", "nodes.join.thread=join", "nodes.join.params.owe_nothing=true"});
    FAIL("no fault raised");
  } catch (const RuntimeFault& e) {
    CHECK(std::string(e.what()).find("which answers an input, while it owed no answer") != std::string::npos);
  }
}

TEST_CASE("emitting while handling a feedback input is a runtime fault", "[executor][feedback]") {
  const auto file = writeFile(freshDir("fbemit") / "g.yaml", kLoop);
  for (const char* type : {"deterministic", "threaded"}) {
    INFO(type);
    try {
      runAndRead(file, {std::string("executor.type=") + type, "nodes.a_{i}.params.emit_on_feedback=true"});
      FAIL("no fault raised");
    } catch (const RuntimeFault& e) {
      CHECK(std::string(e.what()).find("emitted while handling a feedback input") != std::string::npos);
    }
  }
}

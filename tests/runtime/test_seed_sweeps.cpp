// Seed sweeps (docs/performance.md): `imanav run --runs N --jobs J`, shards
// `--seeds A-B` and `imanav report --merge` give the bytes of one serial
// `--runs N`; the sweep record and its errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "imanav/runtime/run_summary.hpp"
#include "imanav/runtime/seed_sweep.hpp"
#include "imanav_cli.hpp"
#include "test_files.hpp"

using namespace imanav;
using imanav::test::freshDir;
using imanav::test::readFile;
using imanav::test::runImanav;
namespace fs = std::filesystem;

namespace {

const std::string kGraph = std::string(IMANAV_SOURCE_DIR) + "/configs/paper/single_imu_gps.yaml";
// 10 s of the paper flight: a few hundredths of a second per seed.
const std::string kShort = " --set vars.duration=10";

// `imanav run` of the short paper graph into out with `args`; returns its exit code.
int sweep(const fs::path& out, const std::string& args, std::string* output = nullptr) {
  std::string text;
  const int rc = runImanav("run " + kGraph + " --out " + out.string() + kShort + " " + args, &text);
  if (output) *output = text;
  INFO(text);
  return rc;
}

// Every file under dir (relative path -> bytes), log.txt aside (wall times).
std::map<std::string, std::string> filesOf(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "log.txt") continue;
    files[fs::relative(e.path(), dir).string()] = readFile(e.path());
  }
  return files;
}

// Seed k's folder of sweep `dir`: its files and that it holds a solution CSV and error series.
std::map<std::string, std::string> seedFiles(const fs::path& dir, int k) {
  const fs::path seed = dir / seedRunFolder(k);
  REQUIRE(fs::exists(seed / "summary.json"));
  REQUIRE(fs::exists(seed / "single_imu_gps.csv"));
  REQUIRE(fs::is_directory(seed / "errors"));
  return filesOf(seed);
}

}  // namespace

TEST_CASE("seed ranges: A-B or A, 1 <= A <= B", "[sweep]") {
  CHECK(parseSeedRange("3-7").first == 3);
  CHECK(parseSeedRange("3-7").last == 7);
  CHECK(parseSeedRange("3-7").count() == 5);
  CHECK(parseSeedRange("12").first == 12);
  CHECK(parseSeedRange("12").last == 12);
  CHECK(formatSeedRange({4, 4}) == "4");
  CHECK(formatSeedRange({1, 8}) == "1-8");
  for (const char* bad : {"", "0", "0-3", "5-2", "a", "1-", "-3", "1-2-3", "1 -2", "+1", "99999999999"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parseSeedRange(bad), Catch::Contains("expected A-B or A"));
  }
  CHECK(sweepSummaryName({1, 4}, false) == "summary.json");
  CHECK(sweepSummaryName({5, 8}, true) == "summary-5-8.json");
}

TEST_CASE("the sweep record round-trips, and a summary without one is written as before", "[sweep]") {
  RunSummary s;
  s.pipelines["p"].values = {{"v", 0.5}};
  CHECK(runSummaryJson(s) == "{\"pipelines\": {\"p\": {\"v\": 0.5}}}\n");
  s.sweep = SweepRecord{"00ff", 3, 9};
  const auto dir = freshDir("sweep-record");
  test::writeFile(dir / "s.json", runSummaryJson(s));
  const RunSummary back = readRunSummary((dir / "s.json").string());
  REQUIRE(back.sweep);
  CHECK(back.sweep->config_hash == "00ff");
  CHECK(back.sweep->first_seed == 3);
  CHECK(back.sweep->last_seed == 9);
  CHECK(back.pipelines.at("p").values.at("v") == 0.5);
  CHECK(runSummaryJson(back) == runSummaryJson(s));
}

TEST_CASE("the configuration hash ignores the seed and sees every other value", "[sweep]") {
  const std::string h = sweepConfigHash(kGraph, {"vars.duration=10"});
  CHECK(h.size() == 16);
  CHECK(sweepConfigHash(kGraph, {"vars.duration=10", "vars.seed=7"}) == h);
  CHECK(sweepConfigHash(kGraph, {"vars.seed=2", "vars.duration=10"}) == h);
  CHECK(sweepConfigHash(kGraph, {"vars.duration=11"}) != h);
  CHECK(sweepConfigHash(kGraph, {"vars.duration=10", "executor.type=threaded"}) != h);
}

TEST_CASE("seed sweeps: --runs 4 --jobs 2 writes the bytes of --runs 4", "[sweep]") {
  const auto dir = freshDir("sweep-jobs");
  REQUIRE(sweep(dir / "serial", "--runs 4") == 0);
  std::string output;
  REQUIRE(sweep(dir / "jobs", "--runs 4 --jobs 2", &output) == 0);
  const std::string summary = readFile(dir / "serial" / "summary.json");
  CHECK(readFile(dir / "jobs" / "summary.json") == summary);
  const RunSummary mean = readRunSummary((dir / "jobs" / "summary.json").string());
  REQUIRE(mean.sweep);
  CHECK(mean.sweep->first_seed == 1);
  CHECK(mean.sweep->last_seed == 4);
  CHECK(mean.pipelines.at("single_imu_gps").values.count("velocity_rmse_std"));
  for (int k = 1; k <= 4; ++k) {
    INFO("seed " << k);
    CHECK(seedFiles(dir / "jobs", k) == seedFiles(dir / "serial", k));
    // One log per seed, its own run only (the serial run too).
    for (const char* run : {"serial", "jobs"}) {
      const std::string log = readFile(dir / run / seedRunFolder(k) / "log.txt");
      INFO(run << " log:\n" << log);
      CHECK(log.find("messages delivered") != std::string::npos);
      CHECK(log.find("messages delivered") == log.rfind("messages delivered"));
    }
  }
  // The seeds differ from one another (vars.seed reaches the simulator).
  CHECK(readFile(dir / "jobs" / "run_1" / "single_imu_gps.csv") != readFile(dir / "jobs" / "run_2" / "single_imu_gps.csv"));
  // Each seed's output as one block of lines prefixed with its seed, in seed order.
  const auto first2 = output.find("[seed 2]"), last1 = output.rfind("[seed 1]");
  CHECK(first2 != std::string::npos);
  CHECK(last1 < first2);
  CHECK(output.find("mean over 4 seeds (1-4)") != std::string::npos);
}

TEST_CASE("shards --seeds 1-2 and 3-4, merged, equal --runs 4", "[sweep]") {
  const auto dir = freshDir("sweep-shards");
  REQUIRE(sweep(dir / "all", "--runs 4") == 0);
  REQUIRE(sweep(dir / "a", "--seeds 1-2") == 0);
  REQUIRE(sweep(dir / "b", "--seeds 3-4 --jobs 2") == 0);
  CHECK(fs::exists(dir / "a" / "summary-1-2.json"));
  CHECK(!fs::exists(dir / "a" / "summary.json"));
  for (int k = 1; k <= 4; ++k) {
    INFO("seed " << k);
    CHECK(seedFiles(dir / (k <= 2 ? "a" : "b"), k) == seedFiles(dir / "all", k));
  }
  std::string output;
  REQUIRE(runImanav("report --merge " + (dir / "a").string() + " " + (dir / "b").string() + " --out " +
                        (dir / "merged").string(),
                    &output) == 0);
  INFO(output);
  CHECK(readFile(dir / "merged" / "summary.json") == readFile(dir / "all" / "summary.json"));
  // Shards sharing one folder (GNU parallel, a Slurm array), single seeds included.
  REQUIRE(sweep(dir / "one", "--seeds 1-3") == 0);
  REQUIRE(sweep(dir / "one", "--seeds 4") == 0);
  CHECK(fs::exists(dir / "one" / "summary-4-4.json"));
  REQUIRE(runImanav("report --merge " + (dir / "one").string() + " --out " + (dir / "one-merged").string()) == 0);
  CHECK(readFile(dir / "one-merged" / "summary.json") == readFile(dir / "all" / "summary.json"));
  // A full run's folder merges into itself unchanged.
  REQUIRE(runImanav("report --merge " + (dir / "all").string() + " --out " + (dir / "again").string()) == 0);
  CHECK(readFile(dir / "again" / "summary.json") == readFile(dir / "all" / "summary.json"));
}

TEST_CASE("merging refuses overlapping, missing and foreign shards", "[sweep]") {
  const auto dir = freshDir("sweep-merge-errors");
  REQUIRE(sweep(dir / "a", "--seeds 1-2") == 0);
  REQUIRE(sweep(dir / "b", "--seeds 2-3") == 0);
  REQUIRE(sweep(dir / "c", "--seeds 5-6") == 0);
  REQUIRE(sweep(dir / "d", "--seeds 3-4 --set vars.imus=4") == 0);
  REQUIRE(runImanav("run " + kGraph + " --out " + (dir / "plain").string() + kShort) == 0);
  const auto merge = [&](std::initializer_list<const char*> dirs, std::string* output) {
    std::string args;
    for (const char* d : dirs) {
      args += ' ';
      args += (dir / d).string();
    }
    return runImanav("report --merge" + args + " --out " + (dir / "out").string(), output);
  };
  std::string output;
  CHECK(merge({"a", "b"}, &output) == 1);
  CHECK_THAT(output, Catch::Contains("seed 2 is in two shards") && Catch::Contains("summary-1-2.json") &&
                         Catch::Contains("summary-2-3.json"));
  CHECK(merge({"a", "c"}, &output) == 1);
  CHECK_THAT(output, Catch::Contains("seeds 3-4 of 1-6 missing"));
  CHECK(merge({"a", "d"}, &output) == 1);
  CHECK_THAT(output, Catch::Contains("configurations differ") && Catch::Contains("config_hash"));
  CHECK(merge({"a", "plain"}, &output) == 1);
  CHECK_THAT(output, Catch::Contains("holds no seed sweep summary"));
  CHECK(merge({"a", "nowhere"}, &output) == 1);
  CHECK_THAT(output, Catch::Contains("is not a folder"));
  // A seed's summary removed after the shard was written.
  fs::remove(dir / "c" / "run_6" / "summary.json");
  CHECK(runImanav("report --merge " + (dir / "c").string() + " --out " + (dir / "out").string(), &output) == 1);
  CHECK_THAT(output, Catch::Contains("run_6/summary.json is missing"));
  CHECK(!fs::exists(dir / "out" / "summary.json"));
  CHECK(runImanav("report --merge " + (dir / "a").string() + " --out " + (dir / "a").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("is one of the merged folders"));
  CHECK(!fs::exists(dir / "a" / "summary.json"));
  CHECK(runImanav("report --merge " + (dir / "a").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("--merge requires --out"));
}

TEST_CASE("a failing seed fails the sweep with its error, serial and in jobs", "[sweep]") {
  const auto dir = freshDir("sweep-fail");
  // sim_single.imu_count = (seed + 1) % 4: 0, out of range, for seed 3 only.
  const std::string bad = "--set 'nodes.sim_single.params.imu_count=${(seed + 1) % 4}' ";
  for (const char* jobs : {"", "--jobs 2"}) {
    INFO(jobs);
    const fs::path out = dir / (std::string(jobs).empty() ? "serial" : "jobs");
    std::string output;
    CHECK(sweep(out, bad + "--runs 4 " + jobs, &output) == 2);
    INFO(output);
    CHECK_THAT(output, Catch::Contains("seed 3 failed") && Catch::Contains("(sim_ima) is out of range: 0") &&
                           Catch::Contains(seedRunFolder(3)));
    // Serially, seeds 1 and 2 ran before; with jobs, seed 3 may start (and
    // stop the others) before either of them finished.
    if (std::string(jobs).empty()) CHECK(fs::exists(out / "run_2" / "summary.json"));
    CHECK(!fs::exists(out / "summary.json"));
  }
  std::string output;
  CHECK(sweep(dir / "x", "--seeds 5-2", &output) == 2);
  CHECK_THAT(output, Catch::Contains("expected A-B or A"));
  CHECK(sweep(dir / "x", "--seeds 1-2 --runs 2", &output) == 2);
  CHECK_THAT(output, Catch::Contains("excludes"));
  CHECK(sweep(dir / "x", "--runs 2 --jobs 0", &output) == 2);
}

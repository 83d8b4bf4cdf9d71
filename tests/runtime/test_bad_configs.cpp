// Every file in tests/data/bad-configs/ is deliberately broken in one way and
// says in its first line where the error is and what it says:
//   # expect: LINE:COLUMN message fragment
// The graph loader must report exactly that, and `imanav validate` must print
// it and exit non-zero.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "imanav/runtime/graph.hpp"

namespace fs = std::filesystem;
using namespace imanav;

namespace {

struct Expectation {
  int line = 0;
  int column = 0;
  std::string fragment;
};

Expectation expectationOf(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  std::smatch m;
  const std::regex re(R"(^# expect: (\d+):(\d+) (.+)$)");
  REQUIRE(std::regex_match(first, m, re));
  return {std::stoi(m[1]), std::stoi(m[2]), m[3]};
}

std::vector<fs::path> badConfigs() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(IMANAV_SOURCE_DIR) / "tests/data/bad-configs")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::pair<int, std::string> runCommand(const std::string& cmd) {
  std::array<char, 4096> buf{};
  std::string out;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  REQUIRE(pipe);
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

}  // namespace

TEST_CASE("each bad config reports its located error", "[config][bad-configs]") {
  PluginRegistry registry;
  std::vector<std::string> errors;
  registry.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
  const auto files = badConfigs();
  REQUIRE(files.size() >= 15);
  for (const auto& file : files) {
    INFO(file.filename().string());
    const Expectation want = expectationOf(file);
    try {
      const GraphSpec spec = loadGraphSpec(file.string());
      Graph::build(spec, registry);
      FAIL("no error reported");
    } catch (const ConfigError& e) {
      REQUIRE(!e.issues().empty());
      const ConfigIssue& first = e.issues().front();
      INFO(e.what());
      REQUIRE(first.where.known());
      CHECK(fs::path(*first.where.file).filename() == file.filename());
      CHECK(first.where.line == want.line);
      CHECK(first.where.column == want.column);
      CHECK_THAT(first.message, Catch::Contains(want.fragment));
      CHECK(!first.hint.empty());
    }
  }
}

TEST_CASE("imanav validate prints the located error and exits non-zero", "[config][bad-configs][cli]") {
  const std::string imanav = std::string(IMANAV_BINARY_DIR) + "/bin/imanav";
  for (const auto& file : badConfigs()) {
    INFO(file.filename().string());
    const Expectation want = expectationOf(file);
    const auto [code, output] = runCommand(imanav + " validate " + file.string());
    CHECK(code == 2);
    CHECK_THAT(output, Catch::Contains(file.filename().string() + ":" + std::to_string(want.line) + ":" +
                                       std::to_string(want.column) + ": error: "));
    CHECK_THAT(output, Catch::Contains(want.fragment));
    CHECK_THAT(output, Catch::Contains("hint: "));
  }
}

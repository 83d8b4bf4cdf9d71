#include <catch2/catch.hpp>

#include "imanav/runtime/plugin_registry.hpp"
#include "runtime_fixtures.hpp"

using imanav::PluginLoadError;
using imanav::PluginRegistry;

namespace {
const std::string kDir = IMANAV_TEST_PLUGIN_DIR;
}

TEST_CASE("a good plugin loads and exposes its descriptor", "[loader]") {
  PluginRegistry r;
  const auto& d = r.loadLibrary(kDir + "/libimanav_test_ticker.so");
  CHECK(d.name == "test_ticker");
  CHECK(d.kind == imanav::PluginKind::Source);
  CHECK(d.abi_version == imanav::kAbiVersion);
  CHECK(d.params.find("rate_hz") != nullptr);
  CHECK(d.ports.size() == 2);
  REQUIRE(r.find("test_ticker") == &d);
  auto node = d.create_node();
  REQUIRE(node);
  CHECK(node->asSource() != nullptr);
}

TEST_CASE("loading the same file twice is idempotent", "[loader]") {
  PluginRegistry r;
  const auto& a = r.loadLibrary(kDir + "/libimanav_test_mixer.so");
  const auto& b = r.loadLibrary(kDir + "/libimanav_test_mixer.so");
  CHECK(&a == &b);
  CHECK(r.names().size() == 1);
}

TEST_CASE("an ABI mismatch is refused with a message naming the file", "[loader]") {
  PluginRegistry r;
  const std::string path = kDir + "/broken/libimanav_test_abi_mismatch.so";
  try {
    r.loadLibrary(path);
    FAIL("loaded a mismatched plugin");
  } catch (const PluginLoadError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains(path));
    CHECK_THAT(msg, Catch::Contains("ABI version 999"));
    CHECK_THAT(msg, Catch::Contains("rebuild"));
  }
  CHECK(r.names().empty());
}

TEST_CASE("a missing file is refused with its name", "[loader]") {
  PluginRegistry r;
  REQUIRE_THROWS_WITH(r.loadLibrary("/nonexistent/libimanav_x.so"),
                      Catch::Contains("/nonexistent/libimanav_x.so") && Catch::Contains("does not exist"));
}

TEST_CASE("a library without the entry symbol is not a plugin", "[loader]") {
  PluginRegistry r;
  const std::string path = kDir + "/broken/libtest_not_a_plugin.so";
  REQUIRE_THROWS_WITH(r.loadLibrary(path), Catch::Contains(path) && Catch::Contains("not an imanav plugin") &&
                                               Catch::Contains("imanav_plugin_abi"));
}

TEST_CASE("a file that is no shared library is refused", "[loader]") {
  const auto dir = imanav::test::freshDir("notso");
  const auto path = imanav::test::writeFile(dir / "libimanav_text.so", "just text\n");
  PluginRegistry r;
  REQUIRE_THROWS_WITH(r.loadLibrary(path), Catch::Contains(path) && Catch::Contains("cannot load"));
}

TEST_CASE("a duplicate plugin name is refused naming both files", "[loader]") {
  PluginRegistry r;
  r.loadLibrary(kDir + "/libimanav_test_ticker.so");
  const std::string dup = kDir + "/duplicate/libimanav_test_duplicate.so";
  REQUIRE_THROWS_WITH(r.loadLibrary(dup), Catch::Contains(dup) && Catch::Contains("duplicate plugin name 'test_ticker'") &&
                                              Catch::Contains("libimanav_test_ticker.so"));
}

TEST_CASE("loading a directory collects errors and keeps the good plugins", "[loader]") {
  PluginRegistry r;
  std::vector<std::string> errors;
  r.loadDirectory(kDir + "/broken", errors);
  CHECK(errors.size() == 2);
  r.loadDirectory(kDir, errors);
  CHECK(r.find("test_ticker"));
  CHECK(r.find("test_mixer"));
  CHECK(r.find("test_recorder"));
  r.loadDirectory("/nonexistent-dir", errors);
  CHECK_THAT(errors.back(), Catch::Contains("/nonexistent-dir"));
}

TEST_CASE("the built-in filter plugins load and build filters", "[loader]") {
  PluginRegistry r;
  std::vector<std::string> errors;
  r.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
  for (const char* name : {"ukf", "ekf", "ckf", "srukf"}) {
    INFO(name);
    const auto* d = r.find(name);
    REQUIRE(d);
    CHECK(d->kind == imanav::PluginKind::Filter);
    imanav::IssueList issues;
    auto params = imanav::validateParams(d->params, nullptr, {}, name, issues);
    REQUIRE(issues.empty());
    auto f = d->create_filter(params);
    REQUIRE(f);
    CHECK(f->name() == name);
  }
}

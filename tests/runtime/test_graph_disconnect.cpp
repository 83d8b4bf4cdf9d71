// `disconnect:` removes connections of an included file (graph_spec.cpp).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "imanav/base/config_error.hpp"
#include "imanav/runtime/graph_spec.hpp"

using namespace imanav;
namespace fs = std::filesystem;

namespace {

fs::path writeGraphs(const std::string& name, const std::string& overlay) {
  const fs::path dir = fs::temp_directory_path() / ("imanav_disconnect_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << "graph: base\nnodes:\n  a: {plugin: sim_ima}\n  b: {plugin: metrics}\n"
                                      "connections:\n  - a.gnss -> b.nav\n  - a.truth -> b.truth\n";
  std::ofstream(dir / "top.yaml") << "include: base.yaml\nnodes:\n  c: {plugin: gnss_outage}\n" << overlay;
  return dir / "top.yaml";
}

bool has(const GraphSpec& g, const std::string& from, const std::string& to) {
  for (const auto& c : g.connections)
    if (c.from.str() == from && c.to.str() == to) return true;
  return false;
}

}  // namespace

TEST_CASE("disconnect removes an included connection, the including file adds its own", "[graph_spec]") {
  const GraphSpec g = loadGraphSpec(
      writeGraphs("ok", "disconnect:\n  - a.gnss -> b.nav\nconnections:\n  - a.gnss -> c.gnss\n").string());
  CHECK_FALSE(has(g, "a.gnss", "b.nav"));
  CHECK(has(g, "a.truth", "b.truth"));
  CHECK(has(g, "a.gnss", "c.gnss"));
  CHECK(g.connections.size() == 2);
}

TEST_CASE("disconnect of a connection that does not exist is an error at its line", "[graph_spec]") {
  const std::string file = writeGraphs("missing", "disconnect:\n  - a.imu -> b.nav\n").string();
  CHECK_THROWS_WITH(loadGraphSpec(file), Catch::Contains("top.yaml:5:5") && Catch::Contains("disconnect 'a.imu -> b.nav' matches no connection"));
  const std::string scalar = writeGraphs("scalar", "disconnect: a.gnss -> b.nav\n").string();
  CHECK_THROWS_WITH(loadGraphSpec(scalar), Catch::Contains("`disconnect:` must be a list"));
}

// Static descriptor checks on in-memory descriptors.
#include <catch2/catch.hpp>

#include "imanav/conformance/descriptor_checks.hpp"

using namespace imanav;
using namespace imanav::conformance;

namespace {

class Idle final : public Node {
 public:
  void configure(NodeContext&) override {}
};

PluginDescriptor validSource() {
  PluginDescriptor d;
  d.name = "my_source_2";
  d.kind = PluginKind::Source;
  d.version = "1.0";
  d.summary = "a source";
  d.params.real("rate").def(10.0).in(1, 100).help("rate");
  d.params.text("mode").def("a").oneOf({"a", "b"}).help("mode");
  d.params.text("file").req().help("input file");
  d.ports = {PortSpec::output("imu", MessageType::Imu, "samples")};
  d.create_node = [] { return std::make_unique<Idle>(); };
  return d;
}

bool mentions(const std::vector<std::string>& issues, const std::string& what) {
  for (const auto& i : issues) {
    if (i.find(what) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("identifiers are non-empty [a-z0-9_]+") {
  CHECK(isIdentifier("ukf"));
  CHECK(isIdentifier("layer_2_fusion"));
  CHECK_FALSE(isIdentifier(""));
  CHECK_FALSE(isIdentifier("Ukf"));
  CHECK_FALSE(isIdentifier("my-plugin"));
  CHECK_FALSE(isIdentifier("a b"));
}

TEST_CASE("a valid descriptor has no issues") { CHECK(descriptorIssues(validSource()).empty()); }

TEST_CASE("each descriptor fault is reported") {
  using Mutate = void (*)(PluginDescriptor&);
  const std::vector<std::pair<Mutate, std::string>> cases = {
      {[](PluginDescriptor& d) { d.name = "My.Source"; }, "is not [a-z0-9_]+"},
      {[](PluginDescriptor& d) { d.version.clear(); }, "no version"},
      {[](PluginDescriptor& d) { d.summary.clear(); }, "no summary"},
      {[](PluginDescriptor& d) { d.create_node = nullptr; }, "no create_node"},
      {[](PluginDescriptor& d) { d.ports.clear(); }, "no output port"},
      {[](PluginDescriptor& d) { d.ports.push_back(PortSpec::input("x", MessageType::Nav, "x")); }, "input ports"},
      {[](PluginDescriptor& d) { d.ports.push_back(d.ports[0]); }, "declared twice"},
      {[](PluginDescriptor& d) { d.ports[0].doc.clear(); }, "port 'imu' has no doc"},
      {[](PluginDescriptor& d) { d.params.real("rate").def(1.0).help("again"); }, "'rate' is declared twice"},
      {[](PluginDescriptor& d) { d.params.real("gain").def(std::int64_t{1}).help("g"); }, "its default is not"},
      {[](PluginDescriptor& d) { d.params.real("gain").def(0.5).in(1, 2).help("g"); }, "outside its own range"},
      {[](PluginDescriptor& d) { d.params.real("gain").def(1.5).in(2, 1).help("g"); }, "empty range"},
      {[](PluginDescriptor& d) { d.params.real("gain").def(1.0); }, "'gain' has no doc"},
      {[](PluginDescriptor& d) { d.params.text("s").def("x").oneOf({"x", ""}).help("s"); }, "empty choice"},
      {[](PluginDescriptor& d) { d.params.text("s").def("z").oneOf({"x", "y"}).help("s"); }, "not one of its choices"},
      {[](PluginDescriptor& d) { d.params.integer("n").def(std::int64_t{1}).req().help("n"); }, "required yet"},
      {[](PluginDescriptor& d) { d.params.flag("f").def(true).in(0, 1).help("f"); }, "not numeric"},
      {[](PluginDescriptor& d) { d.params.reals("l").def(std::vector<double>{1, 5}).in(0, 2).help("l"); },
       "default 5 is outside"},
  };
  for (const auto& [mutate, expected] : cases) {
    PluginDescriptor d = validSource();
    mutate(d);
    const auto issues = descriptorIssues(d);
    INFO(expected);
    CHECK(mentions(issues, expected));
  }
}

TEST_CASE("ports belong to node kinds; factories to their kind") {
  PluginDescriptor d = validSource();
  d.kind = PluginKind::Filter;
  const auto issues = descriptorIssues(d);
  CHECK(mentions(issues, "filter plugin declares ports"));
  CHECK(mentions(issues, "no create_filter"));
  CHECK(mentions(issues, "sets create_node"));
  d = validSource();
  d.kind = PluginKind::Fusion;
  CHECK(mentions(descriptorIssues(d), "at least one input and one output"));
}

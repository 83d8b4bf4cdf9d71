// Non-conforming sink: a descriptor breaking the rules — an upper-case name,
// no summary, a parameter whose default has the wrong type and no doc, a
// choice default that is not among its choices, a port declared twice.
#include "imanav/runtime/plugin.hpp"

namespace {

class Quiet final : public imanav::Node {
 public:
  void configure(imanav::NodeContext&) override {}
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "Test-Bad-Descriptor";
  d.kind = imanav::PluginKind::Sink;
  d.version = "0.1";
  d.params.real("gain").def(std::int64_t{2});
  d.params.text("mode").def("fast").oneOf({"slow", "precise"}).help("operating mode");
  d.ports = {imanav::PortSpec::input("nav", imanav::MessageType::Nav, "solutions"),
             imanav::PortSpec::input("nav", imanav::MessageType::Nav, "the same name again")};
  d.create_node = [] { return std::make_unique<Quiet>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

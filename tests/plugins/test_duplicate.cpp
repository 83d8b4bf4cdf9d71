// A second library that claims the name `test_ticker`: the loader must refuse it.
#include "imanav/runtime/plugin.hpp"

namespace {
imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_ticker";
  d.kind = imanav::PluginKind::Sink;
  d.version = "0.1";
  d.summary = "duplicate name";
  d.ports = {imanav::PortSpec::input("nav", imanav::MessageType::Nav, "x")};
  d.create_node = []() -> std::unique_ptr<imanav::Node> { return nullptr; };
  return d;
}
}  // namespace

IMANAV_PLUGIN(describe)

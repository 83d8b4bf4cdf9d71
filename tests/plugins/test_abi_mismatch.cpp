// Built with IMANAV_ABI_VERSION=999: the loader must refuse it.
#include "imanav/runtime/plugin.hpp"

namespace {
imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_abi_mismatch";
  d.kind = imanav::PluginKind::Sink;
  d.version = "0.1";
  return d;
}
}  // namespace

IMANAV_PLUGIN(describe)

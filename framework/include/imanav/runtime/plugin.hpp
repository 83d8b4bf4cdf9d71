#pragma once
// Plugin descriptors and the export macro. Each plugin shared library exports,
// through Boost.DLL, two C symbols: `imanav_plugin_abi` (checked first, so a
// mismatched library is refused before any C++ object crosses the boundary)
// and `imanav_plugin_descriptor`.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <boost/config.hpp>

#include "imanav/runtime/node.hpp"
#include "imanav/runtime/params.hpp"
#include "imanav/runtime/ports.hpp"

#ifndef IMANAV_ABI_VERSION
#define IMANAV_ABI_VERSION 2
#endif

namespace imanav {

inline constexpr std::uint32_t kAbiVersion = IMANAV_ABI_VERSION;

enum class PluginKind { Source, Filter, Fusion, Sink, Tool };

std::string_view pluginKindName(PluginKind k);

struct PluginDescriptor {
  std::string name;     // unique, used in YAML `plugin:` fields
  PluginKind kind = PluginKind::Fusion;
  std::string version;  // the plugin's own version
  std::uint32_t abi_version = kAbiVersion;
  std::string summary;  // one line
  ParamSchema params;
  PortList ports;       // empty for filters and tools
  // Nodes (sources, fusion layers, sinks):
  std::function<std::unique_ptr<Node>()> create_node;
  // Filters: builds an estimator from validated parameters.
  std::function<std::unique_ptr<filters::Filter>(const ParamSet&)> create_filter;
};

using PluginAbiFn = std::uint32_t();
using PluginDescriptorFn = const PluginDescriptor*();

inline constexpr const char* kPluginAbiSymbol = "imanav_plugin_abi";
inline constexpr const char* kPluginDescriptorSymbol = "imanav_plugin_descriptor";

}  // namespace imanav

// Use once per plugin library: IMANAV_PLUGIN(makeDescriptor) where
// `imanav::PluginDescriptor makeDescriptor()` builds the descriptor.
#define IMANAV_PLUGIN(factory)                                                          \
  extern "C" BOOST_SYMBOL_EXPORT std::uint32_t imanav_plugin_abi() {                    \
    return IMANAV_ABI_VERSION;                                                          \
  }                                                                                     \
  extern "C" BOOST_SYMBOL_EXPORT const ::imanav::PluginDescriptor* imanav_plugin_descriptor() { \
    static const ::imanav::PluginDescriptor descriptor = factory();                     \
    return &descriptor;                                                                 \
  }

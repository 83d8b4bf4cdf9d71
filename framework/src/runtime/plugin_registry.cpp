#include "imanav/runtime/plugin_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

namespace imanav {

namespace fs = std::filesystem;

std::string_view pluginKindName(PluginKind k) {
  switch (k) {
    case PluginKind::Source: return "source";
    case PluginKind::Filter: return "filter";
    case PluginKind::Fusion: return "fusion";
    case PluginKind::Sink: return "sink";
    case PluginKind::Tool: return "tool";
  }
  return "?";
}

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

const PluginDescriptor& PluginRegistry::loadLibrary(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw PluginLoadError(path + ": plugin file does not exist");
  const std::string canonical = fs::weakly_canonical(path, ec).string();
  for (const auto& [name, p] : plugins_) {
    if (p.path == canonical) return *p.descriptor;
  }
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code load_ec;
  lib->load(canonical, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, load_ec);
  if (load_ec) {
    throw PluginLoadError(path + ": cannot load shared library: " + load_ec.message() +
                          " (is it built for this machine, are its dependencies installed?)");
  }
  if (!lib->has(kPluginAbiSymbol) || !lib->has(kPluginDescriptorSymbol)) {
    throw PluginLoadError(path + ": not an imanav plugin: entry symbol '" +
                          std::string(lib->has(kPluginAbiSymbol) ? kPluginDescriptorSymbol : kPluginAbiSymbol) +
                          "' is missing (a plugin exports it with IMANAV_PLUGIN(...))");
  }
  const std::uint32_t abi = lib->get<PluginAbiFn>(kPluginAbiSymbol)();
  if (abi != kAbiVersion) {
    throw PluginLoadError(path + ": plugin ABI version " + std::to_string(abi) +
                          " does not match the framework's ABI version " + std::to_string(kAbiVersion) +
                          "; rebuild the plugin against this framework");
  }
  const PluginDescriptor* d = lib->get<PluginDescriptorFn>(kPluginDescriptorSymbol)();
  if (!d || d->name.empty()) throw PluginLoadError(path + ": plugin descriptor has no name");
  if (d->abi_version != kAbiVersion) {
    throw PluginLoadError(path + ": descriptor ABI version " + std::to_string(d->abi_version) +
                          " does not match the framework's " + std::to_string(kAbiVersion));
  }
  if (auto it = plugins_.find(d->name); it != plugins_.end()) {
    throw PluginLoadError(path + ": duplicate plugin name '" + d->name + "', already loaded from " +
                          it->second.path);
  }
  const bool is_filter = d->kind == PluginKind::Filter;
  if (is_filter ? !d->create_filter : (d->kind != PluginKind::Tool && !d->create_node)) {
    throw PluginLoadError(path + ": plugin '" + d->name + "' of kind " +
                          std::string(pluginKindName(d->kind)) + " has no factory");
  }
  plugins_[d->name] = LoadedPlugin{canonical, lib, d};
  return *d;
}

void PluginRegistry::loadDirectory(const std::string& dir, std::vector<std::string>& errors) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    errors.push_back(dir + ": plugin directory does not exist");
    return;
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".so") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      loadLibrary(f);
    } catch (const PluginLoadError& e) {
      errors.push_back(e.what());
    }
  }
}

const PluginDescriptor* PluginRegistry::find(const std::string& name) const {
  auto it = plugins_.find(name);
  return it == plugins_.end() ? nullptr : it->second.descriptor;
}

const LoadedPlugin* PluginRegistry::plugin(const std::string& name) const {
  auto it = plugins_.find(name);
  return it == plugins_.end() ? nullptr : &it->second;
}

std::vector<const PluginDescriptor*> PluginRegistry::all() const {
  std::vector<const PluginDescriptor*> out;
  for (const auto& [name, p] : plugins_) out.push_back(p.descriptor);
  return out;
}

std::vector<std::string> PluginRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, p] : plugins_) out.push_back(name);
  return out;
}

std::vector<std::string> PluginRegistry::defaultSearchPaths() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("IMANAV_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string item;
    while (std::getline(s, item, ':')) {
      if (!item.empty()) out.push_back(item);
    }
  }
  boost::dll::fs::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (!ec) out.push_back((fs::path(exe.string()).parent_path().parent_path() / "lib" / "imanav" / "plugins").string());
  return out;
}

}  // namespace imanav

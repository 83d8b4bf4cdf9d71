#pragma once
// Finds and loads plugin libraries (Boost.DLL) and keeps them loaded while
// anything they created lives.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "imanav/runtime/plugin.hpp"

namespace boost::dll {
class shared_library;
}

namespace imanav {

class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedPlugin {
  std::string path;
  std::shared_ptr<boost::dll::shared_library> library;
  const PluginDescriptor* descriptor = nullptr;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads one library; throws PluginLoadError naming the file on a missing
  // file, a missing entry symbol, an ABI mismatch or a duplicate name.
  const PluginDescriptor& loadLibrary(const std::string& path);
  // Loads every `*.so` in a directory (non-recursive, sorted by name).
  // Errors are collected in `errors` (one message each) instead of thrown.
  void loadDirectory(const std::string& dir, std::vector<std::string>& errors);

  const PluginDescriptor* find(const std::string& name) const;
  const LoadedPlugin* plugin(const std::string& name) const;
  std::vector<const PluginDescriptor*> all() const;  // sorted by name
  std::vector<std::string> names() const;

  // The built-in plugin folder relative to the running executable
  // (<exe>/../lib/imanav/plugins), plus IMANAV_PLUGIN_PATH entries.
  static std::vector<std::string> defaultSearchPaths();

 private:
  std::map<std::string, LoadedPlugin> plugins_;
};

}  // namespace imanav

#pragma once
// Loading a file named by a path parameter, with failures turned into a
// ConfigError located at the parameter (the file's own file:line:column
// stays in the message).
#include <exception>
#include <string>

#include "imanav/base/config_error.hpp"
#include "imanav/runtime/node.hpp"

namespace imanav::sources {

template <class Load>
auto loadParamFile(const NodeContext& ctx, const std::string& param, const char* what, Load&& load) {
  const std::string path = ctx.resolvePath(param);
  try {
    return load(path);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(ctx.params.where(param), "node '" + ctx.id + "': bad " + what + " file: " + e.what(),
                      "fix the file or point '" + param + "' at another one");
  }
}

}  // namespace imanav::sources

#pragma once
// Finding the configuration files shipped with imanav (configs/ in the
// source tree, share/imanav/configs after install).
#include <string>
#include <vector>

namespace imanav {

// Directories searched, in order: $IMANAV_CONFIG_DIR, <exe>/../share/imanav/configs,
// and the source tree's configs/ this build came from.
std::vector<std::string> configSearchPath();
std::string configSearchPathText();

// Absolute path of configs/<relative>, or "" when not found.
std::string findConfigFile(const std::string& relative);

}  // namespace imanav

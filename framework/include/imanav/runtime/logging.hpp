#pragma once
// spdlog set-up: one logger per node, levels from YAML or the command line,
// all sharing the stderr sink and (when a run writes files) a log file.
#include <memory>
#include <string>

#include <spdlog/logger.h>

namespace imanav::logging {

// Sets the global default level and, when `file` is not empty, the file
// sink (replacing an earlier one) that every logger created afterwards also
// writes to.
void configure(const std::string& level, const std::string& file = {});
std::shared_ptr<spdlog::logger> get(const std::string& name, const std::string& level = {});
spdlog::level::level_enum parseLevel(const std::string& level);  // throws std::invalid_argument
bool isLevelName(const std::string& level);

}  // namespace imanav::logging

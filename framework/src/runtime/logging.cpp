#include "imanav/runtime/logging.hpp"

#include <mutex>
#include <stdexcept>
#include <vector>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace imanav::logging {

namespace {
struct State {
  std::mutex mutex;
  std::vector<spdlog::sink_ptr> sinks;  // stderr, then the run's log file if any
  spdlog::level::level_enum level = spdlog::level::info;
};
State& state() {
  static State s;
  if (s.sinks.empty()) s.sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  return s;
}
}  // namespace

bool isLevelName(const std::string& level) {
  return level == "trace" || level == "debug" || level == "info" || level == "warn" ||
         level == "error" || level == "critical" || level == "off";
}

spdlog::level::level_enum parseLevel(const std::string& level) {
  if (!isLevelName(level)) {
    throw std::invalid_argument("unknown log level '" + level +
                                "' (use trace, debug, info, warn, error, critical or off)");
  }
  return spdlog::level::from_str(level);
}

void configure(const std::string& level, const std::string& file) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  if (!level.empty()) s.level = parseLevel(level);
  if (!file.empty()) {
    // One run, one file: a later run of the same process (the seeds of a
    // sweep) writes to its own file only.
    s.sinks.resize(1);
    s.sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(file, true));
  }
  spdlog::drop_all();
}

std::shared_ptr<spdlog::logger> get(const std::string& name, const std::string& level) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  auto logger = spdlog::get(name);
  if (!logger) {
    logger = std::make_shared<spdlog::logger>(name, s.sinks.begin(), s.sinks.end());
    logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
    logger->set_level(s.level);
    spdlog::register_logger(logger);
  }
  if (!level.empty()) logger->set_level(parseLevel(level));
  return logger;
}

}  // namespace imanav::logging

#include "imanav/io/data_error.hpp"

#include <memory>
#include <utility>

#include "imanav/base/config_error.hpp"

namespace imanav::io {
namespace {

// The format of every located error of imanav (ConfigIssue::format).
std::string formatWhat(const std::string& file, std::size_t line, std::size_t column,
                       const std::string& message, const std::string& hint) {
  const SourceLocation where{std::make_shared<const std::string>(file), static_cast<int>(line),
                             static_cast<int>(column)};
  return ConfigIssue{where, message, hint}.format();
}

}  // namespace

DataError::DataError(std::string file, std::size_t line, std::size_t column, std::string message,
                     std::string hint)
    : std::runtime_error(formatWhat(file, line, column, message, hint)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)),
      hint_(std::move(hint)) {}

}  // namespace imanav::io

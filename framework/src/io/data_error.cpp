#include "imanav/io/data_error.hpp"

#include <utility>

namespace imanav::io {
namespace {

std::string formatWhat(const std::string& file, std::size_t line, std::size_t column,
                       const std::string& message, const std::string& hint) {
  std::string what = file;
  if (line > 0) {
    what.append(":").append(std::to_string(line));
    if (column > 0) what.append(":").append(std::to_string(column));
  }
  what.append(": error: ").append(message);
  if (!hint.empty()) what.append("\n  hint: ").append(hint);
  return what;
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

#pragma once
// The exception type of the io library for bad or missing data (DataError),
// located by file, line and column. A bad YAML configuration file read by
// the io library is the framework's one imanav::ConfigError
// (base/config_error.hpp), located the same way.
#include <cstddef>
#include <stdexcept>
#include <string>

#include "imanav/base/config_error.hpp"

namespace imanav::io {

// The exception type of the readers and writers: bad or missing
// data, located by file, line and column so the user can go and look.
// what() reads "FILE:LINE:COLUMN: error: MESSAGE" followed by "\n  hint: HINT"
// when a hint is given. LINE and COLUMN are 1-based; 0 means "not meaningful"
// and is left out (a missing file has neither, a wrong column count has no column).
class DataError : public std::runtime_error {
 public:
  DataError(std::string file, std::size_t line, std::size_t column, std::string message,
            std::string hint = {});

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string message_;
  std::string hint_;
};

}  // namespace imanav::io

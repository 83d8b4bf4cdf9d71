#pragma once
// The exception types of the io library: bad or missing data (DataError) and
// bad configuration files read by the io library (ConfigError), both located
// by file, line and column.
#include <cstddef>
#include <stdexcept>
#include <string>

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

// A bad option in a YAML configuration; file() is the YAML file (or the source
// name given to the parser), line() and column() come from YAML::Node::Mark().
class ConfigError : public DataError {
 public:
  using DataError::DataError;
};

}  // namespace imanav::io

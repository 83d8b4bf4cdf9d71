#pragma once
// Configuration errors carry the file, line and column of the YAML that
// caused them, and a hint on how to fix it.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace imanav {

struct SourceLocation {
  std::shared_ptr<const std::string> file;  // shared among all nodes of one file
  int line = 0;                             // 1-based; 0 = unknown
  int column = 0;                           // 1-based; 0 = unknown

  std::string str() const;  // "file:line:column"
  bool known() const { return file != nullptr; }

  // A location in the file `file` (line, column 1-based; 0 = not meaningful).
  static SourceLocation in(std::string file, int line = 0, int column = 0);
};

struct ConfigIssue {
  SourceLocation where;
  std::string message;
  std::string hint;

  std::string format() const;  // "file:line:col: error: message\n  hint: ..."
};

// Thrown when a configuration is invalid; holds every problem found.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigIssue> issues);
  ConfigError(SourceLocation where, std::string message, std::string hint = {});

  const std::vector<ConfigIssue>& issues() const { return issues_; }
  // The first issue's parts (a file reader throws one issue): the file name
  // ("" if unknown), line and column (0 = not meaningful), message, hint.
  std::string file() const;
  int line() const { return first().where.line; }
  int column() const { return first().where.column; }
  const std::string& message() const { return first().message; }
  const std::string& hint() const { return first().hint; }

 private:
  const ConfigIssue& first() const;

  std::vector<ConfigIssue> issues_;
};

// Collects issues during validation so that one run reports all of them.
class IssueList {
 public:
  void add(SourceLocation where, std::string message, std::string hint = {});
  bool empty() const { return issues_.empty(); }
  void throwIfAny() const;
  const std::vector<ConfigIssue>& issues() const { return issues_; }

 private:
  std::vector<ConfigIssue> issues_;
};

// "Did you mean ...?" helper: the candidate closest to `word` by edit
// distance, or empty when none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace imanav

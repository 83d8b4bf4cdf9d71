#include "imanav/base/config_error.hpp"

#include <algorithm>
#include <sstream>

namespace imanav {

std::string SourceLocation::str() const {
  std::ostringstream s;
  s << (file ? *file : std::string("<unknown>"));
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  return s.str();
}

SourceLocation SourceLocation::in(std::string file, int line, int column) {
  return {std::make_shared<const std::string>(std::move(file)), line, column};
}

std::string ConfigIssue::format() const {
  std::string out = where.str() + ": error: " + message;
  if (!hint.empty()) out += "\n  hint: " + hint;
  return out;
}

namespace {
std::string joinIssues(const std::vector<ConfigIssue>& issues) {
  std::string out;
  for (const auto& i : issues) {
    if (!out.empty()) out += '\n';
    out += i.format();
  }
  return out;
}
}  // namespace

ConfigError::ConfigError(std::vector<ConfigIssue> issues)
    : std::runtime_error(joinIssues(issues)), issues_(std::move(issues)) {}

ConfigError::ConfigError(SourceLocation where, std::string message, std::string hint)
    : ConfigError(std::vector<ConfigIssue>{{std::move(where), std::move(message), std::move(hint)}}) {}

const ConfigIssue& ConfigError::first() const {
  static const ConfigIssue none;
  return issues_.empty() ? none : issues_.front();
}

std::string ConfigError::file() const {
  const SourceLocation& w = first().where;
  return w.file ? *w.file : std::string();
}

void IssueList::add(SourceLocation where, std::string message, std::string hint) {
  issues_.push_back({std::move(where), std::move(message), std::move(hint)});
}

void IssueList::throwIfAny() const {
  if (!issues_.empty()) throw ConfigError(issues_);
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace imanav

#include "imanav/conformance/check_line.hpp"

#include <cstdio>

namespace imanav::conformance {

namespace {
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

std::string formatLine(const CheckLine& line) {
  std::string out = line.skipped ? (line.pass ? "SKIP " : "FAIL ") : (line.pass ? "PASS " : "FAIL ");
  out += line.plugin + " " + line.check;
  if (!line.measure.empty()) {
    out += "  " + line.measure + "=" + number(line.measured);
    if (!line.bound.empty()) out += " (" + line.bound + ")";
  }
  if (!line.detail.empty()) out += "  " + line.detail;
  return out;
}

Tally tally(const std::vector<CheckLine>& lines) {
  Tally t;
  for (const auto& l : lines) {
    if (!l.pass) ++t.failed;
    else if (l.skipped) ++t.skipped;
    else ++t.passed;
  }
  return t;
}

std::string formatTally(const Tally& t) {
  std::string out = std::to_string(t.passed) + " passed, " + std::to_string(t.failed) + " failed";
  if (t.skipped) out += ", " + std::to_string(t.skipped) + " skipped";
  return out;
}

const CheckLine* findLine(const std::vector<CheckLine>& lines, const std::string& check) {
  for (const auto& l : lines) {
    if (l.check == check) return &l;
  }
  return nullptr;
}

}  // namespace imanav::conformance

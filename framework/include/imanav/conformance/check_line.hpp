#pragma once
// One result line of the plugin conformance kit: which plugin, which check,
// pass or fail, and the number it measured against its bound.
#include <string>
#include <vector>

namespace imanav::conformance {

struct CheckLine {
  std::string plugin;
  std::string check;
  bool pass = false;
  bool skipped = false;  // not run (e.g. needs parameters); counts as passed unless strict
  double measured = 0.0;
  double threshold = 0.0;
  std::string measure;  // what `measured` is, e.g. "max|dx|"
  std::string bound;    // e.g. "<= 1e-09", "in [3.922, 4.079]"
  std::string detail;
};

// "PASS ukf linear_gaussian_equals_kf  max|dx|=2.8e-14 (<= 1e-09)  detail"
std::string formatLine(const CheckLine& line);

struct Tally {
  int passed = 0;
  int failed = 0;
  int skipped = 0;
};
Tally tally(const std::vector<CheckLine>& lines);
// "N passed, M failed" (", K skipped" when any were skipped).
std::string formatTally(const Tally& t);

// The first line named `check`, or null.
const CheckLine* findLine(const std::vector<CheckLine>& lines, const std::string& check);

}  // namespace imanav::conformance

#pragma once
// Helpers shared by the conformance checks (private to the library).
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "imanav/filters/conformance.hpp"

namespace imanav::filters::conformance {

// Same shape and same bits (so NaN == NaN, and -0 != +0).
template <class A, class B>
bool bitEqual(const A& a, const B& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// max(a, b) where NaN counts as +infinity.
inline double worse(double a, double b) {
  if (std::isnan(b)) b = std::numeric_limits<double>::infinity();
  return a < b ? b : a;
}

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

inline CheckResult result(const char* name, bool pass, double measured, double threshold,
                          std::string detail) {
  return CheckResult{name, pass, measured, threshold, std::move(detail)};
}

// Runs body(); a thrown exception or a null filter fails the check.
template <class Body>
CheckResult guarded(const char* name, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return result(name, false, 0.0, 0.0, std::string("exception: ") + e.what());
  } catch (...) {
    return result(name, false, 0.0, 0.0, "unknown exception");
  }
}

inline std::unique_ptr<Filter> build(const FilterFactory& make) {
  std::unique_ptr<Filter> f = make ? make() : nullptr;
  if (!f) throw std::runtime_error("factory returned no filter");
  return f;
}

}  // namespace imanav::filters::conformance

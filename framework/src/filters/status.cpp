#include "imanav/filters/status.hpp"

#include <cstdarg>
#include <cstdio>

namespace imanav::filters {

const char* toString(StatusCode code) {
  switch (code) {
    case StatusCode::Ok: return "Ok";
    case StatusCode::NonFiniteInput: return "NonFiniteInput";
    case StatusCode::NotPositiveDefinite: return "NotPositiveDefinite";
    case StatusCode::DimensionMismatch: return "DimensionMismatch";
    case StatusCode::InvalidTimeStep: return "InvalidTimeStep";
    case StatusCode::NumericalFailure: return "NumericalFailure";
  }
  return "Unknown";
}

FilterStatus FilterStatus::error(StatusCode code, const char* fmt, ...) {
  FilterStatus s;
  s.code_ = code;
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(s.message_, kMessageSize, fmt, args);
  va_end(args);
  return s;
}

}  // namespace imanav::filters

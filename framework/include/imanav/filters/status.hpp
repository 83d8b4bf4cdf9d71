#pragma once
// Result of every filter operation. Fixed-size message, never allocates.
#include <cstddef>

namespace imanav::filters {

enum class StatusCode {
  Ok,
  NonFiniteInput,       // NaN or Inf in x, P, Q, z or R
  NotPositiveDefinite,  // R, P, S (or Q not positive semi-definite)
  DimensionMismatch,    // sizes of model, state, z, Q or R disagree
  InvalidTimeStep,      // dt <= 0 or non-finite
  NumericalFailure,     // model returned garbage, or the result lost definiteness
};

const char* toString(StatusCode code);

class FilterStatus {
 public:
  static constexpr std::size_t kMessageSize = 120;

  FilterStatus() = default;
  static FilterStatus success() { return FilterStatus(); }
  // printf-style message, truncated to kMessageSize - 1 characters.
  [[gnu::format(printf, 2, 3)]] static FilterStatus error(StatusCode code, const char* fmt, ...);

  StatusCode code() const { return code_; }
  bool ok() const { return code_ == StatusCode::Ok; }
  const char* message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::Ok;
  char message_[kMessageSize] = {};
};

}  // namespace imanav::filters

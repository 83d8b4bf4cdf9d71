#pragma once
// Interchangeable estimators for every layer: the engines take a factory so
// that each local filter, the joint filter and the baselines own a filter.
#include <functional>
#include <memory>
#include <string_view>

#include "imanav/filters/filter.hpp"

namespace imanav::fusion {

enum class FilterKind { kUkf, kEkf, kCkf, kSrUkf };

const char* toString(FilterKind kind);
// "ukf", "ekf", "ckf", "srukf"; throws std::invalid_argument otherwise.
FilterKind filterKindFromString(std::string_view name);

using FilterFactory = std::function<std::unique_ptr<filters::Filter>()>;

// Default parameters of each filter (UKF: the paper's eqs. 8-20, docs/filters.md).
std::unique_ptr<filters::Filter> makeFilter(FilterKind kind);
FilterFactory factoryFor(FilterKind kind);

}  // namespace imanav::fusion

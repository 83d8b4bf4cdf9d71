#pragma once
// Interchangeable estimators for every layer: the layers and engines take a
// factory so that each local filter, the joint filter and the baselines own
// a filter. The framework makes filters one way, a filter plugin by name
// (imanav::filterFactory in runtime/filter_factory.hpp, used by every node
// through the `filter` parameter); the maths library only sees the factory.
#include <functional>
#include <memory>

#include "imanav/filters/filter.hpp"

namespace imanav::fusion {

using FilterFactory = std::function<std::unique_ptr<filters::Filter>()>;

}  // namespace imanav::fusion

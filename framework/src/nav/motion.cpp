#include "imanav/nav/motion.hpp"

namespace imanav::nav {

double MotionDefinition::duration() const {
  double t = 0.0;
  for (const auto& s : segments) t += s.duration;
  return t;
}

const char* segmentTypeName(SegmentType t) {
  for (const auto& [name, type] : kSegmentTypeNames) {
    if (type == t) return name;
  }
  return "?";
}

}  // namespace imanav::nav

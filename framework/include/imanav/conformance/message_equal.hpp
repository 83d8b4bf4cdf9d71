#pragma once
// Field-by-field, bit-exact equality of messages (no memcmp of padding):
// doubles compare by their bits, so NaN equals NaN and -0 differs from +0.
#include "imanav/runtime/messages.hpp"

namespace imanav::conformance {

bool sameMessage(const Message& a, const Message& b);

}  // namespace imanav::conformance

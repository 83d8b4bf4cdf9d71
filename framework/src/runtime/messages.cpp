#include "imanav/runtime/messages.hpp"

#include <array>

namespace imanav {

namespace {
constexpr std::array<std::string_view, kMessageTypeCount> kNames = {"imu", "gnss", "nav", "error_state",
                                                                    "health"};
static_assert(std::variant_size_v<Message> == kMessageTypeCount);
}  // namespace

std::string_view messageTypeName(MessageType t) { return kNames[static_cast<std::size_t>(t)]; }

bool parseMessageType(std::string_view name, MessageType& out) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) {
      out = static_cast<MessageType>(i);
      return true;
    }
  }
  return false;
}

}  // namespace imanav

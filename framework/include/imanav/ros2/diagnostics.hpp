#pragma once
// A node's HealthStatus (the fusion decisions: an IMU excluded, a GNSS fix
// gated out) as diagnostic_msgs/DiagnosticArray (docs/ros2.md): one
// DiagnosticStatus, level OK / WARN / ERROR from Ok / Degraded / Fault,
// name "imanav/<node>", message the status text, values imus_used and
// imus_configured; stamped with the data's time. The strings live in this
// object, sized once, so setting a status allocates nothing.
#include <array>
#include <string>

#include "diagnostic_msgs/msg/DiagnosticArray_.h"
#include "imanav/runtime/messages.hpp"

namespace imanav::ros2 {

class DiagnosticsMessage {
 public:
  DiagnosticsMessage();
  DiagnosticsMessage(const DiagnosticsMessage&) = delete;  // the message points into this object
  DiagnosticsMessage& operator=(const DiagnosticsMessage&) = delete;

  // The message for `h`, valid until the next call.
  const diagnostic_msgs_msg_dds__DiagnosticArray_& set(const HealthStatus& h);

 private:
  std::string name_, message_, hardware_id_;
  std::array<std::array<char, 16>, 2> numbers_{};
  std::array<diagnostic_msgs_msg_dds__KeyValue_, 2> values_{};
  diagnostic_msgs_msg_dds__DiagnosticStatus_ status_{};
  diagnostic_msgs_msg_dds__DiagnosticArray_ array_{};
};

}  // namespace imanav::ros2

#include "imanav/ros2/diagnostics.hpp"

#include <charconv>

#include "imanav/ros2/nav_messages.hpp"

namespace imanav::ros2 {

namespace {

std::uint8_t levelOf(HealthLevel level) {
  switch (level) {
    case HealthLevel::Ok: return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_OK_;
    case HealthLevel::Degraded: return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_WARN_;
    case HealthLevel::Fault: return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_ERROR_;
  }
  return diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_ERROR_;
}

void writeNumber(std::uint32_t v, std::array<char, 16>& out) {
  const auto end = std::to_chars(out.data(), out.data() + out.size() - 1, v).ptr;
  *end = '\0';
}

}  // namespace

DiagnosticsMessage::DiagnosticsMessage() {
  name_.reserve(sizeof("imanav/") + ProducerName::capacity());
  message_.reserve(decltype(HealthStatus::text)::capacity() + 1);
  values_[0].key_ = const_cast<char*>("imus_used");
  values_[1].key_ = const_cast<char*>("imus_configured");
  values_[0].value_ = numbers_[0].data();
  values_[1].value_ = numbers_[1].data();
  status_.hardware_id_ = hardware_id_.data();
  status_.values_._length = status_.values_._maximum = 2;
  status_.values_._buffer = values_.data();
  array_.status_._length = array_.status_._maximum = 1;
  array_.status_._buffer = &status_;
  array_.header_.frame_id_ = hardware_id_.data();  // ""
}

const diagnostic_msgs_msg_dds__DiagnosticArray_& DiagnosticsMessage::set(const HealthStatus& h) {
  array_.header_.stamp_ = ros2Time(h.header.t);
  status_.level_ = levelOf(h.level);
  name_.assign("imanav/").append(h.node.view());
  message_.assign(h.text.view());
  status_.name_ = name_.data();
  status_.message_ = message_.data();
  writeNumber(h.imus_used, numbers_[0]);
  writeNumber(h.imus_configured, numbers_[1]);
  return array_;
}

}  // namespace imanav::ros2

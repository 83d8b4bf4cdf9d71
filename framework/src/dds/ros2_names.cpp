#include "imanav/dds/ros2_names.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "imanav/dds/topic_name.hpp"

namespace imanav::dds {

namespace {

bool isAlnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

[[noreturn]] void refuse(std::string_view what, std::string_view name, const std::string& why) {
  throw std::invalid_argument("ROS 2 " + std::string(what) + " '" + std::string(name) + "': " + why);
}

// Splits a ROS 2 name at '/' into its tokens, checking the rules above.
// `absolute_only`: the name must start with '/'.
std::vector<std::string_view> tokens(std::string_view name, std::string_view what, bool absolute_only) {
  if (name.empty()) refuse(what, name, "empty");
  if (absolute_only && name.front() != '/') refuse(what, name, "must start with '/'");
  for (const char c : name) {
    if (c == '~' || c == '{' || c == '}') {
      refuse(what, name, "private names (~) and substitutions ({...}) need a ROS node; write the full name");
    }
    if (!isAlnum(c) && c != '_' && c != '/') {
      refuse(what, name, std::string("'") + c + "' is not allowed (letters, digits, '_' and '/')");
    }
  }
  if (name.find("//") != std::string_view::npos) refuse(what, name, "'//' is not allowed");
  if (name.find("__") != std::string_view::npos) refuse(what, name, "'__' is not allowed");
  if (name.size() > 1 && name.back() == '/') refuse(what, name, "must not end with '/'");
  std::vector<std::string_view> out;
  std::size_t start = name.front() == '/' ? 1 : 0;
  while (start < name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string_view token = name.substr(start, end - start);
    if (isDigit(token.front())) refuse(what, name, "the token '" + std::string(token) + "' starts with a digit");
    out.push_back(token);
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string ros2TopicName(std::string_view ros_topic, std::string_view ros_namespace) {
  const auto topic = tokens(ros_topic, "topic", false);
  if (topic.empty()) refuse("topic", ros_topic, "'/' alone is not a topic");
  std::string out(kRos2TopicPrefix);
  if (ros_topic.front() != '/') {
    for (const auto t : tokens(ros_namespace, "namespace", true)) out.append("/").append(t);
  }
  for (const auto t : topic) out.append("/").append(t);
  if (out.size() > kMaxTopicNameLength) {
    refuse("topic", ros_topic, "the DDS topic '" + out + "' is longer than " + std::to_string(kMaxTopicNameLength) +
                                   " characters");
  }
  return out;
}

std::string ros2DdsTypeName(std::string_view ros_type) {
  const auto parts = tokens(ros_type, "type", false);
  if (ros_type.front() == '/' || parts.size() != 3 || parts[1] != "msg") {
    refuse("type", ros_type, "expected <package>/msg/<Type>, e.g. sensor_msgs/msg/Imu");
  }
  std::string out(parts[0]);
  out.append("::msg::dds_::").append(parts[2]).append("_");
  return out;
}

}  // namespace imanav::dds

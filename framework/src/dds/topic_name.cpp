#include "imanav/dds/topic_name.hpp"

#include <stdexcept>

namespace imanav::dds {

namespace {
bool isTopicChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
}  // namespace

std::string sanitizeTopicSegment(std::string_view segment) {
  std::string out;
  out.reserve(segment.size());
  bool in_run = false;
  for (const char c : segment) {
    if (isTopicChar(c)) {
      if (in_run) out += '_';
      in_run = false;
      out += c;
    } else {
      in_run = true;
    }
  }
  return out.empty() ? std::string("_") : out;
}

std::string topicName(std::string_view graph, std::string_view node, std::string_view port) {
  std::string name = "imanav/" + sanitizeTopicSegment(graph) + "/" + sanitizeTopicSegment(node) + "/" +
                     sanitizeTopicSegment(port);
  if (name.size() > kMaxTopicNameLength) {
    throw std::invalid_argument("DDS topic name '" + name + "' is longer than " +
                                std::to_string(kMaxTopicNameLength) +
                                " characters; shorten the graph, node or port name");
  }
  return name;
}

bool isValidTopicName(std::string_view name) {
  if (name.empty() || name.size() > kMaxTopicNameLength) return false;
  if (name.front() >= '0' && name.front() <= '9') return false;
  for (const char c : name) {
    if (!isTopicChar(c) && c != '/') return false;
  }
  return true;
}

}  // namespace imanav::dds

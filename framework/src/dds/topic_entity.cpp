#include "topic_entity.hpp"

#include <stdexcept>
#include <string>

#include "imanav/dds/dds_error.hpp"
#include "imanav/dds/topic_name.hpp"
#include "topic_types.hpp"

namespace imanav::dds {

dds_entity_t createTopic(const Domain& domain, std::string_view name, MessageType type) {
  const std::string topic(name);
  if (!isValidTopicName(topic)) {
    throw std::invalid_argument("'" + topic + "' is not a valid DDS topic name: use letters, digits, '_' and '/' "
                                "(not starting with a digit, at most 256 characters); see imanav::dds::topicName()");
  }
  const dds_entity_t t = dds_create_topic(domain.participant(), topicType(type).descriptor, topic.c_str(),
                                          nullptr, nullptr);
  if (t < 0) {
    throw DdsError("cannot create DDS topic '" + topic + "' for " + std::string(messageTypeName(type)) + ": " +
                   dds_strretcode(t));
  }
  return t;
}

}  // namespace imanav::dds

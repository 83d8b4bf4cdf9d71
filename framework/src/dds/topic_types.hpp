#pragma once
// The generated topic struct behind each message type.
#include <cstddef>

#include <dds/dds.h>

#include "imanav/runtime/messages.hpp"

namespace imanav::dds {

struct TopicType {
  const dds_topic_descriptor_t* descriptor;
  std::size_t sample_size;
};

const TopicType& topicType(MessageType type);

}  // namespace imanav::dds

#pragma once
// The DDS topic of one imanav stream in the domain's participant.
#include <string_view>

#include <dds/dds.h>

#include "imanav/dds/domain.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::dds {

// Throws std::invalid_argument for an invalid topic name, DdsError when
// Cyclone refuses it. The caller deletes the returned entity.
dds_entity_t createTopic(const Domain& domain, std::string_view name, MessageType type);

}  // namespace imanav::dds

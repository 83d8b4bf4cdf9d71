#pragma once
// The identity of a stream writer on the wire: a 64-bit FNV-1a hash of a name
// the writer's owner gives (for example "<process>/<node>/<port>"), so the
// same writer gets the same id in every run and nothing random is involved.
// Names must be unique per topic; a restarted writer with the same name is
// recognised by readers as a new incarnation of the same stream.
#include <cstdint>
#include <string_view>

namespace imanav::dds {

std::uint64_t writerIdFromName(std::string_view name);

}  // namespace imanav::dds

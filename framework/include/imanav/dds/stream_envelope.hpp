#pragma once
// The envelope that starts every imanav DDS sample (framework/idl/
// stream_envelope.idl): who wrote it, its place in that writer's stream, and
// what it is. Data, watermarks and the end of a stream share one topic, so a
// reliable topic delivers them in the writer's order.
#include <cstdint>
#include <limits>
#include <string_view>

#include "imanav/time.hpp"

namespace imanav::dds {

enum class StreamKind : std::uint32_t {
  Data = 0,       // carries a message
  Watermark = 1,  // no data sample with t <= watermark will follow from this writer
  End = 2,        // the writer closed its stream
};

std::string_view streamKindName(StreamKind k);

// Watermark of a writer that has not announced one yet.
inline constexpr Timestamp kNoWatermark = std::numeric_limits<Timestamp>::min();

struct StreamEnvelope {
  std::uint64_t writer_id = 0;   // writerIdFromName() of the writer's name; the topic's key
  std::uint64_t seq = 0;         // 0, 1, 2, ... per writer, over data, watermarks and END
  StreamKind kind = StreamKind::Data;
  Timestamp watermark = kNoWatermark;  // the writer's latest watermark, on every sample
  std::uint32_t channel = 0;     // data: output channel of an array port (one stream per port)
};

}  // namespace imanav::dds

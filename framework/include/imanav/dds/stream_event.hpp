#pragma once
// What a StreamReader hands out, in order: the writers' data, watermarks and
// ends, and what the transport noticed about them (gaps in a writer's
// sequence numbers, a writer that disappeared, an incompatible QoS, a missed
// deadline, a malformed sample). Fixed-size, so handing one out never
// allocates.
#include <cstdint>
#include <string_view>

#include "imanav/runtime/fixed_string.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::dds {

struct StreamEvent {
  enum class Kind : std::uint8_t {
    Data,             // message, writer, seq
    Watermark,        // watermark, writer, seq: no data with t <= watermark follows from writer
    End,              // writer, seq: the writer closed its stream
    Gap,              // writer, seq (the first sample after the gap), missing (samples lost)
    PublisherLost,    // writer (0 if it never sent anything), text: gone without END
    QosIncompatible,  // text: the topic, the policy and what this reader requests
    DeadlineMissed,   // writer: no sample within the deadline
    Malformed,        // writer, seq, text: a sample that does not decode; dropped
    Refused,          // writer, text: a sample of a writer this reader does not accept
                      // (StreamReader::acceptOnly), dropped; writer 0: an incompatible writer
  };

  Kind kind = Kind::Data;
  std::uint64_t writer = 0;
  std::uint64_t seq = 0;
  std::uint64_t missing = 0;
  std::uint32_t channel = 0;  // Data: the writer's output channel
  Timestamp watermark = 0;
  Message message;
  FixedString<256> text;
};

std::string_view eventKindName(StreamEvent::Kind k);

// Running totals of one reader.
struct ReaderStats {
  std::uint64_t data = 0;
  std::uint64_t watermarks = 0;
  std::uint64_t ends = 0;
  std::uint64_t gaps = 0;              // Gap events
  std::uint64_t missing = 0;           // samples missing over all gaps
  std::uint64_t out_of_order = 0;      // samples whose seq was not above their writer's last (dropped)
  std::uint64_t publishers_lost = 0;
  std::uint64_t qos_incompatible = 0;  // incompatible writers seen
  std::uint64_t deadlines_missed = 0;
  std::uint64_t malformed = 0;
  std::uint64_t refused = 0;           // samples of writers not accepted, and writers of another type
  std::uint64_t lost_by_dds = 0;       // Cyclone's sample-lost count (best effort)
};

}  // namespace imanav::dds

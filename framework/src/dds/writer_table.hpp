#pragma once
// What a reader knows about each writer of its topic: the DDS handles it was
// seen with, the next sequence number expected, and whether it ended or was
// lost. Sequence numbers are checked here: the first sample of a writer (or
// of a new incarnation of it, seen as a new publication handle) sets the
// baseline; a jump is a gap; a number not above the last is stale.
#include <cstdint>
#include <vector>

#include <dds/dds.h>

#include "imanav/dds/stream_envelope.hpp"

namespace imanav::dds {

struct WriterRecord {
  std::uint64_t writer_id = 0;
  dds_instance_handle_t publication = 0;
  dds_instance_handle_t instance = 0;
  std::uint64_t next_seq = 0;
  Timestamp watermark = kNoWatermark;  // the latest the writer announced, on any sample
  bool ended = false;
  bool lost = false;
  bool maybe_gone = false;  // DDS said it may be gone; decided once the reader is drained
};

class WriterTable {
 public:
  enum class Verdict { InOrder, Gap, Stale };
  struct Result {
    Verdict verdict;
    std::uint64_t missing;  // Gap only
    WriterRecord* record;
  };

  WriterTable() { records_.reserve(64); }

  Result accept(std::uint64_t writer_id, dds_instance_handle_t publication, dds_instance_handle_t instance,
                std::uint64_t seq);

  WriterRecord* byInstance(dds_instance_handle_t instance);
  WriterRecord* byPublication(dds_instance_handle_t publication);
  std::vector<WriterRecord>& records() { return records_; }

 private:
  std::vector<WriterRecord> records_;
};

}  // namespace imanav::dds

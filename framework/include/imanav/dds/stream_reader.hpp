#pragma once
// The reading end of one imanav stream: every writer's samples on one DDS
// topic, handed out as StreamEvents in order (per writer: data, watermarks
// and END as written), with gap, loss, QoS and deadline detection.
//
// Gaps: the first sample seen from a writer sets its baseline (a reader that
// joins late does not count what was written before it); afterwards a jump in
// the writer's sequence numbers yields one Gap event with the missing count,
// before the sample that follows the gap. A writer that comes back with the
// same name (a restarted process) is a new incarnation and starts a new
// baseline.
//
// Lost publishers: a writer whose instance loses all writers (process killed,
// liveliness lease expired, deleted without END) or that is no longer
// matched yields one PublisherLost event, after all its data already
// received. A writer that sent END is not lost when it goes away.
//
// Samples are taken in batches into buffers allocated once; in the steady
// state next() does not allocate.
#include <chrono>
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "imanav/dds/domain.hpp"
#include "imanav/dds/qos.hpp"
#include "imanav/dds/stream_event.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::dds {

class StreamReader {
 public:
  // Throws std::invalid_argument for an invalid topic name, DdsError when
  // Cyclone refuses the topic or the reader.
  StreamReader(Domain& domain, std::string_view topic, MessageType type, const QosSpec& qos);
  ~StreamReader();
  StreamReader(const StreamReader&) = delete;
  StreamReader& operator=(const StreamReader&) = delete;

  // The next event, waiting at most `timeout`. False on timeout or after
  // interrupt(); `event` is then unchanged.
  bool next(StreamEvent& event, std::chrono::nanoseconds timeout);

  // Accept the samples of this writer only (a stream with one producer, e.g.
  // a link of a split graph): any other writer's samples are refused and
  // counted (Refused events), so is a writer whose QoS this reader cannot
  // accept (another message type, best effort for a reliable reader, ...;
  // the producer's writer reports a mismatch with this reader itself), and
  // a writer that goes away without having been accepted is not a lost
  // publisher. Call before the first next().
  void acceptOnly(std::uint64_t writer_id);

  // Wakes a next() blocked in another thread (it returns false). Thread-safe.
  void interrupt();
  // Calls `ready` on Cyclone's receive thread whenever samples arrived, so
  // that a caller can take them with next(event, 0) at once instead of
  // waking a thread of its own to wait in next(). Call once, before the
  // first next(); `ready` must not block for long (it holds up every reader
  // of the participant). The listener goes with the reader.
  void onDataAvailable(std::function<void()> ready);

  int matchedWriters() const;
  // Polls until at least `count` writers matched; false on timeout.
  bool waitForWriters(int count, std::chrono::milliseconds timeout) const;

  const ReaderStats& stats() const;
  const std::string& topic() const;
  MessageType type() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace imanav::dds

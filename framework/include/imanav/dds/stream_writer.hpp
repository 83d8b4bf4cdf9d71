#pragma once
// The writing end of one imanav stream: messages of one type, watermarks and
// an END, on one DDS topic, from one named writer.
//
// Every sample carries the envelope (writer id, a sequence number +1 per
// sample from 0, the kind, the writer's latest watermark). The sample struct
// is allocated once, so write() and watermark() never allocate.
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "imanav/dds/domain.hpp"
#include "imanav/dds/qos.hpp"
#include "imanav/dds/sample_codec.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::dds {

class StreamWriter {
 public:
  // Throws std::invalid_argument for an invalid topic name, DdsError when
  // Cyclone refuses the topic or the writer. Readers of the topic that
  // expect another message type report it as QosIncompatible.
  StreamWriter(Domain& domain, std::string_view topic, MessageType type, const QosSpec& qos,
               std::string_view writer_name);
  ~StreamWriter();  // without close(), readers see the writer lost
  StreamWriter(const StreamWriter&) = delete;
  StreamWriter& operator=(const StreamWriter&) = delete;

  // Throws std::invalid_argument for a message of another type or with
  // t <= the last watermark, std::logic_error after close(), DdsError when
  // DDS fails (a reliable write blocked longer than 10 s by a reader that
  // does not keep up).
  // `channel`: the output channel of an array port (all channels of a port
  // share one stream, so their interleaving is kept); 0 otherwise.
  void write(const Message& message, std::uint32_t channel = 0);
  // The message and, in the same sample, the watermark that follows it
  // ("no data with t <= watermark after this one"): one sample where
  // write() and watermark() send two. Throws as both do.
  void write(const Message& message, std::uint32_t channel, Timestamp watermark);

  // "No data with t <= w will follow." Throws std::invalid_argument when w is
  // below the previous watermark, std::logic_error after close().
  void watermark(Timestamp w);

  // Sends END; afterwards write() and watermark() throw. A second call does
  // nothing.
  void close();

  int matchedReaders() const;
  // Polls until at least `count` readers matched; false on timeout.
  bool waitForReaders(int count, std::chrono::milliseconds timeout) const;
  // Waits until every matched reliable reader acknowledged everything
  // written (call before exiting a process); false on timeout.
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) const;
  // Readers whose QoS this writer cannot serve, so far, and the last policy
  // in conflict ("" if none).
  std::uint32_t incompatibleReaders(std::string* last_policy = nullptr) const;

  const std::string& topic() const { return topic_; }
  MessageType type() const { return type_; }
  std::uint64_t writerId() const { return writer_id_; }
  std::uint64_t nextSequence() const { return seq_; }
  bool closed() const { return closed_; }

  // Test hook: the next sample's sequence number jumps by `count`, as if
  // that many samples had been lost on the way.
  void skipSequenceForTesting(std::uint64_t count) { seq_ += count; }

 private:
  void send(StreamKind kind, std::uint32_t channel = 0);
  void checkMessage(const Message& message) const;
  void checkWatermark(Timestamp w) const;

  std::string topic_;
  MessageType type_;
  std::uint64_t writer_id_;
  std::uint64_t seq_ = 0;
  Timestamp watermark_ = kNoWatermark;
  bool closed_ = false;
  SampleBuffer sample_;
  std::int32_t topic_entity_ = 0;
  std::int32_t writer_ = 0;
};

}  // namespace imanav::dds

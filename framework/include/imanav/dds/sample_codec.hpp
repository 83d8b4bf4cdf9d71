#pragma once
// Conversion between imanav::Message and the C structs idlc generates from
// framework/idl/*.idl, bit for bit: doubles are copied as they are (NaN
// payloads and signed zeros included), matrices in Eigen's column-major
// order, quaternions as Eigen's coefficients (x, y, z, w), strings as
// NUL-terminated char arrays.
//
// The generated structs are private to the library; a SampleBuffer holds
// storage for them, allocated once, so the hot path never allocates.
#include <cstddef>
#include <memory>

#include "imanav/dds/stream_envelope.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::dds {

// Storage for `count` samples of the topic struct of one message type,
// zero-initialised.
class SampleBuffer {
 public:
  explicit SampleBuffer(MessageType type, std::size_t count = 1);

  MessageType type() const { return type_; }
  std::size_t count() const { return count_; }
  std::size_t sampleSize() const { return sample_size_; }
  void* at(std::size_t i) { return storage_.get() + i * sample_size_; }
  const void* at(std::size_t i) const { return storage_.get() + i * sample_size_; }

 private:
  struct FreeDeleter {
    void operator()(std::byte* p) const;
  };
  MessageType type_;
  std::size_t count_;
  std::size_t sample_size_;
  std::unique_ptr<std::byte[], FreeDeleter> storage_;
};

// Every topic struct starts with the envelope.
void encodeEnvelope(const StreamEnvelope& envelope, void* sample);
// False when the kind on the wire is not one of StreamKind's values.
bool decodeEnvelope(const void* sample, StreamEnvelope& envelope);

// Fills the payload of a sample of messageType(message)'s topic struct.
void encodeMessage(const Message& message, void* sample);

// Reads the payload of a sample of `type`'s topic struct into `out`.
// Returns nullptr on success, or a description of what is malformed (an
// unterminated string, dim above kMaxErrorStates, an unknown health level);
// `out` is then unspecified.
const char* decodeMessage(MessageType type, const void* sample, Message& out);

}  // namespace imanav::dds

// Fuzz target: the DDS sample codec on malformed samples. The first byte
// selects the topic type; the rest fills the topic struct's bytes (its
// strings are bounded char arrays, so any bytes are a representable sample,
// as a rogue writer could send after Cyclone's CDR checks). Decoding must
// report what is malformed or succeed; a decoded message encodes into a
// sample that decodes again.
#include <algorithm>
#include <cstring>

#include "fuzz_support.hpp"
#include "imanav/dds/sample_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace imanav;
  if (size < 1) return 0;
  const auto type = static_cast<MessageType>(data[0] % kMessageTypeCount);
  dds::SampleBuffer sample(type);
  std::memcpy(sample.at(0), data + 1, std::min(size - 1, sample.sampleSize()));
  dds::StreamEnvelope envelope;
  if (!dds::decodeEnvelope(sample.at(0), envelope)) return 0;
  Message message;
  if (dds::decodeMessage(type, sample.at(0), message) != nullptr) return 0;
  dds::SampleBuffer again(type);
  dds::encodeEnvelope(envelope, again.at(0));
  dds::encodeMessage(message, again.at(0));
  Message back;
  if (const char* why = dds::decodeMessage(type, again.at(0), back))
    imanav::fuzz::finding("a re-encoded sample does not decode", why);
  return 0;
}

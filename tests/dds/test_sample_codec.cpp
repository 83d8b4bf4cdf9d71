// Message <-> generated IDL struct conversion, without DDS in between.
#include <catch2/catch.hpp>

#include <cstring>

#include "imanav/dds/sample_codec.hpp"
#include "sample_messages.hpp"

using namespace imanav;
using namespace imanav::dds;

namespace {
const MessageType kAllTypes[] = {MessageType::Imu, MessageType::Gnss, MessageType::Nav, MessageType::ErrorState,
                                 MessageType::Health};
}

TEST_CASE("every message type converts to its IDL struct and back bit for bit", "[dds][codec]") {
  for (const MessageType type : kAllTypes) {
    SampleBuffer buffer(type);
    for (int i = 0; i < 16; ++i) {
      const Message in = test::sampleMessage(type, i);
      encodeMessage(in, buffer.at(0));
      Message out;
      REQUIRE(decodeMessage(type, buffer.at(0), out) == nullptr);
      INFO(messageTypeName(type) << " sample " << i);
      CHECK(test::bitDifference(in, out) == "");
    }
  }
}

TEST_CASE("the envelope converts both ways and unknown stream kinds are refused", "[dds][codec]") {
  SampleBuffer buffer(MessageType::Nav, 2);
  const StreamEnvelope in{0xFEDC'BA98'7654'3210ull, 42, StreamKind::Watermark, -7};
  encodeEnvelope(in, buffer.at(1));
  StreamEnvelope out;
  REQUIRE(decodeEnvelope(buffer.at(1), out));
  CHECK(out.writer_id == in.writer_id);
  CHECK(out.seq == 42);
  CHECK(out.kind == StreamKind::Watermark);
  CHECK(out.watermark == -7);

  const std::uint32_t bad_kind = 3;
  std::memcpy(static_cast<char*>(buffer.at(1)) + 16, &bad_kind, sizeof bad_kind);  // kind follows two uint64
  CHECK_FALSE(decodeEnvelope(buffer.at(1), out));
}

TEST_CASE("malformed samples are described, not decoded", "[dds][codec]") {
  SECTION("ErrorStateEstimate.dim above 15") {
    SampleBuffer buffer(MessageType::ErrorState);
    ErrorStateEstimate e;
    e.dim = 16;
    encodeMessage(e, buffer.at(0));
    Message out;
    const char* problem = decodeMessage(MessageType::ErrorState, buffer.at(0), out);
    REQUIRE(problem != nullptr);
    CHECK(std::string(problem).find("dim") != std::string::npos);
  }
  SECTION("HealthStatus.level unknown") {
    SampleBuffer buffer(MessageType::Health);
    HealthStatus h;
    h.level = static_cast<HealthLevel>(9);
    encodeMessage(h, buffer.at(0));
    Message out;
    const char* problem = decodeMessage(MessageType::Health, buffer.at(0), out);
    REQUIRE(problem != nullptr);
    CHECK(std::string(problem).find("level") != std::string::npos);
  }
  SECTION("a boolean byte other than 0 or 1 (a fuzzing finding: loading it as bool is undefined)") {
    // Where GnssFix.valid lies: the one byte that differs between false and true.
    SampleBuffer off(MessageType::Gnss), on(MessageType::Gnss);
    GnssFix f;
    f.valid = false;
    encodeMessage(f, off.at(0));
    f.valid = true;
    encodeMessage(f, on.at(0));
    const auto* a = static_cast<const unsigned char*>(off.at(0));
    auto* b = static_cast<unsigned char*>(on.at(0));
    std::size_t at = on.sampleSize();
    for (std::size_t k = 0; k < on.sampleSize(); ++k)
      if (a[k] != b[k]) at = k;
    REQUIRE(at < on.sampleSize());
    Message out;
    REQUIRE(decodeMessage(MessageType::Gnss, on.at(0), out) == nullptr);
    b[at] = 255;
    const char* problem = decodeMessage(MessageType::Gnss, on.at(0), out);
    REQUIRE(problem != nullptr);
    CHECK(std::string(problem) == "GnssFix.valid is not 0 or 1");
  }
  SECTION("a string without its NUL") {
    SampleBuffer buffer(MessageType::Nav);
    encodeMessage(NavSolution{}, buffer.at(0));
    // The producer char array follows the envelope (40 bytes: ids, kind,
    // watermark, channel, padding) and the header (16 bytes).
    std::memset(static_cast<char*>(buffer.at(0)) + 56, 'a', 48);
    Message out;
    const char* problem = decodeMessage(MessageType::Nav, buffer.at(0), out);
    REQUIRE(problem != nullptr);
    CHECK(std::string(problem).find("producer") != std::string::npos);
  }
}

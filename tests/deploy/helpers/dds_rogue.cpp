// A rogue DDS participant for the chaos tests (tools/dds-chaos.py,
// tests/deploy/test_rogue.cpp): it writes on an imanav topic what no imanav
// writer would, until its time is up, and says how much it wrote.
//
//   dds_rogue --topic T --type TYPE --mode garbage|wrong-type [--rate HZ]
//             [--seconds S] [--seed N]
//
//   garbage     samples of the topic's own type filled with random bytes
//               under one writer id of its own (the stream kind is made
//               valid, or Cyclone would refuse to send them). The writer id
//               is the topic's key: a rogue that drew a new one per sample
//               would make every reader keep a DDS instance per sample
//               (docs/reliability.md).
//   wrong-type  samples of another message type on the same topic name
//
// The domain is $IMANAV_DDS_DOMAIN and the configuration imanav's
// (configs/dds/loopback.xml or $IMANAV_DDS_CONFIG), as for imanav itself.
// Prints "dds_rogue: N samples written (M refused by Cyclone)" and exits 0;
// 2 on usage errors, 4 on DDS errors.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <random>
#include <string>
#include <thread>

#include <dds/dds.h>

#include "imanav/dds/domain.hpp"
#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/qos.hpp"
#include "imanav/dds/sample_codec.hpp"
#include "topic_entity.hpp"

using namespace imanav;

namespace {

int usage(const char* why) {
  std::fprintf(stderr, "dds_rogue: %s\nusage: dds_rogue --topic T --type TYPE --mode garbage|wrong-type "
                       "[--rate HZ] [--seconds S] [--seed N]\n", why);
  return 2;
}

// The envelope starts with the writer id; the stream kind sits after it and
// the sequence number.
constexpr std::size_t kKindOffset = 16;

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> o{{"rate", "200"}, {"seconds", "10"}, {"seed", "1"}};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strncmp(argv[i], "--", 2) != 0) return usage("options are --name value");
    o[argv[i] + 2] = argv[i + 1];
  }
  if (argc % 2 == 0) return usage("an option without a value");
  MessageType type{};
  if (!o.count("topic") || !o.count("type") || !parseMessageType(o["type"], type)) return usage("--topic and --type");
  const std::string mode = o["mode"];
  if (mode != "garbage" && mode != "wrong-type") return usage("--mode garbage or wrong-type");
  try {
    const double rate = std::stod(o["rate"]);
    const double seconds = std::stod(o["seconds"]);
    if (!(rate > 0 && rate <= 1e5) || !(seconds > 0)) return usage("--rate in (0, 1e5], --seconds > 0");
    const MessageType wire_type =
        mode == "garbage" ? type : static_cast<MessageType>((static_cast<int>(type) + 1) % kMessageTypeCount);
    dds::Domain domain(dds::Domain::idFromEnvironment(0));
    const dds_entity_t topic = dds::createTopic(domain, o["topic"], wire_type);
    // The QoS imanav's replay links request, so that its readers match and
    // receive what this writes.
    const dds::NativeQos qos(dds::QosSpec::replay());
    const dds_entity_t writer = dds_create_writer(domain.participant(), topic, qos.get(), nullptr);
    if (writer < 0) {
      std::fprintf(stderr, "dds_rogue: cannot create a writer: %s\n", dds_strretcode(writer));
      return 4;
    }
    dds::SampleBuffer sample(wire_type);
    std::mt19937_64 random(std::stoull(o["seed"]));
    auto* bytes = static_cast<unsigned char*>(sample.at(0));
    const std::uint64_t writer_id = random();
    long written = 0, refused = 0;
    const auto period = std::chrono::duration<double>(1.0 / rate);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    auto next = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() < end) {
      for (std::size_t i = 0; i < sample.sampleSize(); ++i) bytes[i] = static_cast<unsigned char>(random());
      const std::uint32_t kind = static_cast<std::uint32_t>(random() % 3);
      std::memcpy(bytes, &writer_id, sizeof writer_id);
      std::memcpy(bytes + kKindOffset, &kind, sizeof kind);
      if (dds_write(writer, sample.at(0)) == DDS_RETCODE_OK) ++written; else ++refused;
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
    dds_delete(writer);
    dds_delete(topic);
    std::printf("dds_rogue: %ld samples written (%ld refused by Cyclone)\n", written, refused);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_rogue: %s\n", e.what());
    return 4;
  }
}

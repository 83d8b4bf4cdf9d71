// One writer and one reader in this process over the loopback configuration.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "dds_test_support.hpp"
#include "sample_messages.hpp"

using namespace imanav;
using namespace imanav::dds;
using namespace std::chrono_literals;
using Kind = StreamEvent::Kind;

TEST_CASE("every message type goes through DDS bit for bit", "[dds][round_trip]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  for (const MessageType type : {MessageType::Imu, MessageType::Gnss, MessageType::Nav, MessageType::ErrorState,
                                 MessageType::Health}) {
    INFO(messageTypeName(type));
    const std::string topic = test::testTopic("round_trip_" + std::string(messageTypeName(type)));
    StreamReader reader(domain, topic, type, QosSpec::replay());
    StreamWriter writer(domain, topic, type, QosSpec::replay(), "round_trip_writer");
    REQUIRE(writer.waitForReaders(1, 5s));
    constexpr int kCount = 40;
    for (int i = 0; i < kCount; ++i) writer.write(test::sampleMessage(type, i));
    for (int i = 0; i < kCount; ++i) {
      const auto e = test::nextEvent(reader, 5s);
      REQUIRE(e);
      REQUIRE(e->kind == Kind::Data);
      CHECK(e->writer == writerIdFromName("round_trip_writer"));
      CHECK(e->seq == static_cast<std::uint64_t>(i));
      INFO("sample " << i);
      CHECK(test::bitDifference(test::sampleMessage(type, i), e->message) == "");
    }
    CHECK(reader.stats().data == kCount);
    CHECK(reader.stats().gaps == 0);
  }
}

TEST_CASE("data, watermarks and END arrive in the writer's order", "[dds][round_trip]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("ordering");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::replay());
  StreamWriter writer(domain, topic, MessageType::Imu, QosSpec::replay(), "ordering_writer");
  REQUIRE(writer.waitForReaders(1, 5s));
  constexpr int kCount = 500;
  for (int i = 0; i < kCount; ++i) {
    writer.write(test::sampleMessage(MessageType::Imu, i));
    writer.watermark(header(test::sampleMessage(MessageType::Imu, i)).t);
  }
  writer.close();
  writer.close();  // a second close does nothing
  CHECK(writer.nextSequence() == 2 * kCount + 1);

  for (int i = 0; i < kCount; ++i) {
    const auto data = test::nextEvent(reader, 5s);
    REQUIRE(data);
    REQUIRE(data->kind == Kind::Data);
    CHECK(data->seq == static_cast<std::uint64_t>(2 * i));
    CHECK(header(data->message).t == header(test::sampleMessage(MessageType::Imu, i)).t);
    const auto mark = test::nextEvent(reader, 5s);
    REQUIRE(mark);
    REQUIRE(mark->kind == Kind::Watermark);
    CHECK(mark->watermark == header(data->message).t);
  }
  const auto end = test::nextEvent(reader, 5s);
  REQUIRE(end);
  CHECK(end->kind == Kind::End);
  CHECK(end->seq == 2 * kCount);
  CHECK_FALSE(test::nextEvent(reader, 300ms));  // nothing after END, not even a lost publisher
  CHECK(reader.stats().ends == 1);
  CHECK(reader.stats().publishers_lost == 0);
}

TEST_CASE("a data sample can carry the watermark that follows it", "[dds][round_trip]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("data_with_watermark");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::replay());
  StreamWriter writer(domain, topic, MessageType::Imu, QosSpec::replay(), "data_with_watermark_writer");
  REQUIRE(writer.waitForReaders(1, 5s));
  constexpr int kCount = 200;
  for (int i = 0; i < kCount; ++i) {
    const Message m = test::sampleMessage(MessageType::Imu, i);
    // Every other sample announces its own time; the others keep the last.
    if (i % 2 == 0) writer.write(m, 0, header(m).t);
    else writer.write(m);
  }
  CHECK(writer.nextSequence() == kCount);  // one sample per message
  Timestamp announced = kNoWatermark;
  for (int i = 0; i < kCount; ++i) {
    const auto data = test::nextEvent(reader, 5s);
    REQUIRE(data);
    REQUIRE(data->kind == Kind::Data);
    CHECK(header(data->message).t == header(test::sampleMessage(MessageType::Imu, i)).t);
    CHECK(header(data->message).t > announced);
    if (i % 2 == 0) {
      const auto mark = test::nextEvent(reader, 5s);
      REQUIRE(mark);
      REQUIRE(mark->kind == Kind::Watermark);
      CHECK(mark->watermark == header(data->message).t);
      announced = mark->watermark;
    }
  }
  CHECK_FALSE(test::nextEvent(reader, 200ms));
  CHECK(reader.stats().data == kCount);
  CHECK(reader.stats().gaps == 0);
  NavSolution nav;
  nav.header.t = 300;
  StreamWriter checked(domain, test::testTopic("data_with_watermark_checked"), MessageType::Nav, QosSpec::replay(),
                       "checked_writer");
  checked.watermark(200);
  CHECK_THROWS_WITH(checked.write(nav, 0, 100), Catch::Contains("below the previous one"));
}

TEST_CASE("writers refuse bad input with a clear error", "[dds][round_trip]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("bad_input");
  StreamWriter writer(domain, topic, MessageType::Nav, QosSpec::replay(), "bad_input_writer");
  CHECK_THROWS_WITH(writer.write(ImuSample{}), Catch::Contains("carries nav, not imu"));
  NavSolution nav;
  nav.header.t = 100;
  writer.watermark(100);
  CHECK_THROWS_WITH(writer.write(nav), Catch::Contains("is not after the watermark 100 ns"));
  CHECK_THROWS_WITH(writer.watermark(99), Catch::Contains("below the previous one"));
  writer.close();
  nav.header.t = 200;
  CHECK_THROWS_AS(writer.write(nav), std::logic_error);
  CHECK_THROWS_AS(StreamWriter(domain, "imanav/bad name", MessageType::Nav, QosSpec::replay(), "w"),
                  std::invalid_argument);
  StreamReader other_type(domain, topic, MessageType::Imu, QosSpec::replay());
  const auto e = test::nextEvent(other_type, 5s);
  REQUIRE(e);
  CHECK(e->kind == Kind::QosIncompatible);
  CHECK_THAT(std::string(e->text.view()), Catch::Contains("a writer carries another message type on this topic"));
  CHECK(other_type.matchedWriters() == 0);
}

TEST_CASE("writing and reading allocate nothing in the steady state", "[dds][round_trip]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("no_alloc");
  StreamReader reader(domain, topic, MessageType::Nav, QosSpec::replay());
  StreamWriter writer(domain, topic, MessageType::Nav, QosSpec::replay(), "no_alloc_writer");
  REQUIRE(writer.waitForReaders(1, 5s));
  std::vector<Message> messages;
  for (int i = 0; i < 200; ++i) messages.push_back(test::sampleMessage(MessageType::Nav, i));
  StreamEvent event;
  auto exchange = [&](int from, int to) {
    int received = 0;
    for (int i = from; i < to; ++i) {
      writer.write(messages[static_cast<std::size_t>(i)]);
      writer.watermark(header(messages[static_cast<std::size_t>(i)]).t);
      while (reader.next(event, 2s)) {
        if (event.kind == Kind::Data) ++received;
        if (event.kind == Kind::Watermark) break;
      }
    }
    return received;
  };
  REQUIRE(exchange(0, 50) == 50);  // warm-up: first writer seen, buffers sized
  alloc_counter::start();
  const int received = exchange(50, 200);
  const long allocations = alloc_counter::stopOperatorNew();
  CHECK(received == 150);
  if (alloc_counter::separatesOperatorNew()) CHECK(allocations == 0);
}

TEST_CASE("domains refuse bad configuration clearly", "[dds][domain]") {
  CHECK_THROWS_WITH(Domain(231, test::kLoopbackConfig), Catch::Contains("above 230"));
  CHECK_THROWS_WITH(Domain(test::testDomainId(), "/nonexistent/loopback.xml"),
                    Catch::Contains("cannot read the DDS configuration file '/nonexistent/loopback.xml'"));
  CHECK_THROWS_WITH(Domain(test::testDomainId(), IMANAV_SOURCE_DIR "/README.md"),
                    Catch::Contains("is not a Cyclone DDS configuration"));
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  CHECK_THROWS_WITH(Domain(test::testDomainId(), test::kLoopbackConfig),
                    Catch::Contains("already exists in this process"));
  CHECK(Domain::defaultConfigPath().find("dds/loopback.xml") != std::string::npos);
}

// A second process (tests/dds/helpers/dds_echo.cpp) on the loopback
// configuration: delivery between processes, and a publisher that is killed.
#include <catch2/catch.hpp>

#include "dds_test_support.hpp"
#include "sample_messages.hpp"

using namespace imanav;
using namespace imanav::dds;
using namespace std::chrono_literals;
using Kind = StreamEvent::Kind;

namespace {

std::vector<std::string> echoCommand(const std::string& topic, const std::string& type, int count,
                                     std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {IMANAV_DDS_ECHO, "--domain", std::to_string(test::testDomainId()),
                                   "--config", test::kLoopbackConfig, "--topic", topic,
                                   "--type", type, "--count", std::to_string(count)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

}  // namespace

TEST_CASE("another process publishes every message type to this one bit for bit", "[dds][multi_process]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string base = test::testTopic("from_child");
  const MessageType types[] = {MessageType::Imu, MessageType::Gnss, MessageType::Nav, MessageType::ErrorState,
                               MessageType::Health};
  std::vector<std::unique_ptr<StreamReader>> readers;
  for (const MessageType t : types) {
    readers.push_back(std::make_unique<StreamReader>(domain, base + "/" + std::string(messageTypeName(t)), t,
                                                     QosSpec::replay()));
  }
  constexpr int kCount = 100;
  test::ChildProcess child(echoCommand(base, "all", kCount, {"--writer", "child/all"}));
  REQUIRE(child.started());
  for (std::size_t k = 0; k < readers.size(); ++k) {
    INFO(messageTypeName(types[k]));
    for (int i = 0; i < kCount; ++i) {
      const auto data = test::nextEvent(*readers[k], 10s);
      REQUIRE(data);
      REQUIRE(data->kind == Kind::Data);
      CHECK(data->writer == writerIdFromName("child/all"));
      CHECK(test::bitDifference(test::sampleMessage(types[k], i), data->message) == "");
      const auto mark = test::nextEvent(*readers[k], 5s);
      REQUIRE(mark);
      CHECK(mark->kind == Kind::Watermark);
    }
    const auto end = test::nextEvent(*readers[k], 5s);
    REQUIRE(end);
    CHECK(end->kind == Kind::End);
    CHECK(readers[k]->stats().gaps == 0);
  }
  CHECK(child.wait(10s) == 0);
}

TEST_CASE("another process echoes this process's stream back", "[dds][multi_process]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string to_child = test::testTopic("to_child");
  const std::string from_child = test::testTopic("echoed");
  StreamReader reader(domain, from_child, MessageType::ErrorState, QosSpec::replay());
  StreamWriter writer(domain, to_child, MessageType::ErrorState, QosSpec::replay(), "parent/error_state");
  test::ChildProcess child(echoCommand(from_child, "error_state", 0, {"--echo-from", to_child}));
  REQUIRE(child.started());
  REQUIRE(writer.waitForReaders(1, 10s));
  constexpr int kCount = 50;
  for (int i = 0; i < kCount; ++i) writer.write(test::sampleMessage(MessageType::ErrorState, i));
  writer.watermark(header(test::sampleMessage(MessageType::ErrorState, kCount)).t);
  writer.close();
  for (int i = 0; i < kCount; ++i) {
    const auto data = test::nextEvent(reader, 10s);
    REQUIRE(data);
    REQUIRE(data->kind == Kind::Data);
    CHECK(test::bitDifference(test::sampleMessage(MessageType::ErrorState, i), data->message) == "");
  }
  const auto mark = test::nextEvent(reader, 5s);
  REQUIRE(mark);
  CHECK(mark->kind == Kind::Watermark);
  CHECK(mark->watermark == header(test::sampleMessage(MessageType::ErrorState, kCount)).t);
  const auto end = test::nextEvent(reader, 5s);
  REQUIRE(end);
  CHECK(end->kind == Kind::End);
  CHECK(child.wait(10s) == 0);
}

TEST_CASE("a publisher process that is killed is reported lost", "[dds][multi_process]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("killed");
  QosSpec qos = QosSpec::replay();
  qos.liveliness_lease_s = 1.0;  // the child offers 0.5 s
  StreamReader reader(domain, topic, MessageType::Nav, qos);
  constexpr int kCount = 20;
  test::ChildProcess child(
      echoCommand(topic, "nav", kCount, {"--lease", "0.5", "--hold", "30", "--writer", "child/nav"}));
  REQUIRE(child.started());
  for (int i = 0; i < kCount; ++i) {
    const auto data = test::nextEvent(reader, 10s, {Kind::Watermark});
    REQUIRE(data);
    REQUIRE(data->kind == Kind::Data);
  }
  const auto killed_at = std::chrono::steady_clock::now();
  child.kill();
  const auto lost = test::nextEvent(reader, 8s, {Kind::Watermark});
  const double detection_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  REQUIRE(lost);
  CHECK(lost->kind == Kind::PublisherLost);
  CHECK(lost->writer == writerIdFromName("child/nav"));
  CHECK_THAT(std::string(lost->text.view()), Catch::Contains("gone without END"));
  CHECK(reader.stats().publishers_lost == 1);
  CHECK(detection_s < 5.0);
  WARN("publisher loss detected " << detection_s << " s after the kill");
  CHECK_FALSE(test::nextEvent(reader, 1500ms));  // reported once
}

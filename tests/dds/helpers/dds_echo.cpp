// The second process of the DDS tests. Publishes the deterministic sample
// messages of tests/dds/sample_messages.hpp, or echoes another topic, over
// the loopback configuration.
//
//   dds_echo --domain N --config FILE --topic T --type TYPE|all --count N
//            [--qos replay|realtime] [--lease S] [--writer NAME] [--hold S]
//            [--echo-from TOPIC]
//
// Once a reader matched (at most 10 s), writes sampleMessage(TYPE, i) for
// i < count, each followed by a watermark at its time, then END, and exits
// when the readers acknowledged everything. `--type all` publishes every
// type, each on T/<type name>. `--hold S` sends no END and stays alive S
// seconds (to be killed). `--echo-from TOPIC` republishes the data and
// watermarks read from TOPIC until its END instead.
// Exit codes: 0 done, 2 usage, 3 no reader or no input in time, 4 DDS error.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "../sample_messages.hpp"
#include "imanav/dds/dds.hpp"

using namespace imanav;
using namespace imanav::dds;
using namespace std::chrono_literals;

namespace {

struct Options {
  std::map<std::string, std::string> values;
  std::string get(const std::string& key, const std::string& fallback = "") const {
    auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
};

int usage(const char* why) {
  std::fprintf(stderr, "dds_echo: %s\n", why);
  return 2;
}

int echo(Domain& domain, const Options& o, MessageType type, const QosSpec& qos) {
  StreamReader in(domain, o.get("echo-from"), type, qos);
  StreamWriter out(domain, o.get("topic"), type, qos, o.get("writer", "dds_echo"));
  if (!out.waitForReaders(1, 10s)) return 3;
  StreamEvent e;
  while (in.next(e, 10s)) {
    if (e.kind == StreamEvent::Kind::Data) out.write(e.message);
    if (e.kind == StreamEvent::Kind::Watermark) out.watermark(e.watermark);
    if (e.kind == StreamEvent::Kind::End) {
      out.close();
      return out.waitForAcknowledgments(10s) ? 0 : 3;
    }
  }
  return 3;
}

int publish(Domain& domain, const Options& o, const std::vector<MessageType>& types, const QosSpec& qos) {
  const bool all = types.size() > 1;
  std::vector<std::unique_ptr<StreamWriter>> writers;
  for (const MessageType t : types) {
    const std::string topic = all ? o.get("topic") + "/" + std::string(messageTypeName(t)) : o.get("topic");
    writers.push_back(std::make_unique<StreamWriter>(domain, topic, t, qos, o.get("writer", "dds_echo")));
  }
  for (const auto& w : writers) {
    if (!w->waitForReaders(1, 10s)) return 3;
  }
  const int count = std::atoi(o.get("count", "10").c_str());
  for (std::size_t k = 0; k < types.size(); ++k) {
    for (int i = 0; i < count; ++i) {
      const Message m = test::sampleMessage(types[k], i);
      writers[k]->write(m);
      writers[k]->watermark(header(m).t);
    }
  }
  if (o.values.count("hold")) {
    std::this_thread::sleep_for(std::chrono::duration<double>(std::atof(o.get("hold").c_str())));
    return 0;
  }
  for (const auto& w : writers) w->close();
  for (const auto& w : writers) {
    if (!w->waitForAcknowledgments(10s)) return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key.rfind("--", 0) != 0) return usage("options are --key value pairs");
    o.values[key.substr(2)] = argv[i + 1];
  }
  if (!o.values.count("domain") || !o.values.count("config") || !o.values.count("topic") || !o.values.count("type")) {
    return usage("--domain, --config, --topic and --type are required");
  }
  std::vector<MessageType> types;
  if (o.get("type") == "all") {
    types = {MessageType::Imu, MessageType::Gnss, MessageType::Nav, MessageType::ErrorState, MessageType::Health};
  } else {
    MessageType t;
    if (!parseMessageType(o.get("type"), t)) return usage("unknown --type");
    types = {t};
  }
  QosSpec qos = o.get("qos", "replay") == "realtime" ? QosSpec::realtime() : QosSpec::replay();
  qos.liveliness_lease_s = std::atof(o.get("lease", "0").c_str());
  try {
    Domain domain(static_cast<std::uint32_t>(std::atoi(o.get("domain").c_str())), o.get("config"));
    if (o.values.count("echo-from")) return echo(domain, o, types.front(), qos);
    return publish(domain, o, types, qos);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_echo: %s\n", e.what());
    return 4;
  }
}

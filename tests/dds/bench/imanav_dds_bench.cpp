// imanav_dds_bench: one-way latency and throughput of imanav streams between
// two processes over the loopback DDS configuration (docs/distributed.md).
//
//   imanav_dds_bench [--count N] [--rate HZ] [--burst N] [--domain D] [--config FILE]
//
// This process reads; it starts itself again as the publisher. For each of
// ImuSample and NavSolution, with the replay (reliable, keep_all) and the
// realtime (best_effort, keep_last 1) QoS:
//   latency:    N samples (default 2000) at HZ (default 1000); each carries
//               its send time (steady clock, which both processes share) as
//               header.t, so receive time - t is the one-way latency;
//   throughput: a burst of N samples (default 50000, replay QoS only) as
//               fast as the writer can go, timed from the first sample to END.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "imanav/dds/dds.hpp"

extern char** environ;

using namespace imanav;
using namespace imanav::dds;
using namespace std::chrono_literals;

namespace {

Timestamp now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Message sampleOf(MessageType type) {
  if (type == MessageType::Imu) return ImuSample{};
  NavSolution nav;
  nav.producer = "bench";
  nav.covariance.setIdentity();
  return nav;
}

QosSpec qosNamed(const std::string& name) { return name == "realtime" ? QosSpec::realtime() : QosSpec::replay(); }

// The publisher process: `count` samples at `rate` Hz (0: as fast as possible), then END.
int publish(Domain& domain, const std::string& topic, MessageType type, const std::string& qos, int count,
            double rate) {
  StreamWriter writer(domain, topic, type, qosNamed(qos), "bench/publisher");
  if (!writer.waitForReaders(1, 10s)) return 3;
  std::this_thread::sleep_for(300ms);  // let the reader's side of discovery settle too
  Message m = sampleOf(type);
  const auto period = rate > 0 ? std::chrono::nanoseconds(static_cast<long long>(1e9 / rate)) : 0ns;
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    if (rate > 0) {
      next += period;
      std::this_thread::sleep_until(next);
    }
    header(m).seq = static_cast<std::uint64_t>(i);
    header(m).t = now();
    writer.write(m);
  }
  writer.close();
  return writer.waitForAcknowledgments(10s) ? 0 : 3;
}

struct Run {
  std::vector<double> latency_us;
  double seconds = 0;  // first sample to END
  std::uint64_t received = 0;
  std::uint64_t missing = 0;
};

Run receive(StreamReader& reader) {
  Run run;
  StreamEvent e;
  Timestamp first = 0;
  while (reader.next(e, 20s)) {
    if (e.kind == StreamEvent::Kind::Data) {
      const Timestamp t = now();
      if (run.received++ == 0) first = t;
      run.latency_us.push_back(static_cast<double>(t - header(e.message).t) * 1e-3);
    } else if (e.kind == StreamEvent::Kind::Gap) {
      run.missing += e.missing;
    } else if (e.kind == StreamEvent::Kind::End) {
      run.seconds = static_cast<double>(now() - first) * 1e-9;
      break;
    }
  }
  return run;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

bool runChild(const std::vector<std::string>& argv, pid_t& pid) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  return posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> o;
  for (int i = 1; i + 1 < argc; i += 2) o[std::string(argv[i]).substr(2)] = argv[i + 1];
  auto opt = [&](const std::string& k, const std::string& d) { return o.count(k) ? o[k] : d; };
  try {
    const auto domain_id = static_cast<std::uint32_t>(
        std::atoi(opt("domain", std::to_string(Domain::idFromEnvironment(1 + ::getpid() % 200))).c_str()));
    const std::string config = opt("config", Domain::defaultConfigPath());
    Domain domain(domain_id, config);

    if (opt("role", "") == "publisher") {
      MessageType type;
      parseMessageType(opt("type", "nav"), type);
      return publish(domain, opt("topic", ""), type, opt("qos", "replay"), std::atoi(opt("count", "0").c_str()),
                     std::atof(opt("rate", "0").c_str()));
    }

    const int count = std::atoi(opt("count", "2000").c_str());
    const double rate = std::atof(opt("rate", "1000").c_str());
    const int burst = std::atoi(opt("burst", "50000").c_str());
    std::printf("imanav_dds_bench: two processes, domain %u, %s\n", domain_id, config.c_str());
    std::printf("%-6s %-9s %-11s %8s %8s %9s %9s %9s %12s\n", "type", "qos", "test", "samples", "missing", "p50_us",
                "p99_us", "max_us", "samples/s");
    int k = 0;
    for (const std::string type_name : {"imu", "nav"}) {
      MessageType type;
      parseMessageType(type_name, type);
      for (const std::string qos : {"replay", "realtime", "burst"}) {
        const bool is_burst = qos == "burst";
        const std::string qos_name = is_burst ? "replay" : qos;
        const std::string topic = "imanav/bench_" + std::to_string(::getpid()) + "/" + std::to_string(k++);
        StreamReader reader(domain, topic, type, qosNamed(qos_name));
        pid_t pid = -1;
        const std::vector<std::string> child = {"/proc/self/exe", "--role", "publisher", "--domain",
                                                std::to_string(domain_id), "--config", config, "--topic", topic,
                                                "--type", type_name, "--qos", qos_name,
                                                "--count", std::to_string(is_burst ? burst : count),
                                                "--rate", is_burst ? "0" : std::to_string(rate)};
        if (!runChild(child, pid)) {
          std::fprintf(stderr, "imanav_dds_bench: cannot start the publisher process\n");
          return 1;
        }
        const Run run = receive(reader);
        int status = 0;
        ::waitpid(pid, &status, 0);
        std::printf("%-6s %-9s %-11s %8llu %8llu %9.1f %9.1f %9.1f %12.0f\n", type_name.c_str(), qos_name.c_str(),
                    is_burst ? "throughput" : "latency", static_cast<unsigned long long>(run.received),
                    static_cast<unsigned long long>(run.missing), percentile(run.latency_us, 0.5),
                    percentile(run.latency_us, 0.99), percentile(run.latency_us, 1.0),
                    run.seconds > 0 ? static_cast<double>(run.received) / run.seconds : 0.0);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imanav_dds_bench: %s\n", e.what());
    return 1;
  }
}

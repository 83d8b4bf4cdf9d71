#include "bench_handover.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "child_process.hpp"
#include "commands.hpp"
#include "imanav/dds/dds.hpp"

namespace imanav::cli {

namespace {

using namespace imanav::dds;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

Timestamp now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Message sampleOf(MessageType type) {
  if (type == MessageType::Imu) return ImuSample{};
  if (type == MessageType::ErrorState) {
    ErrorStateEstimate e;
    e.producer = "bench";
    e.dim = 9;
    e.covariance.setIdentity();
    return e;
  }
  NavSolution nav;
  nav.producer = "bench";
  nav.covariance.setIdentity();
  return nav;
}

QosSpec qosNamed(const std::string& name) { return name == "realtime" ? QosSpec::realtime() : QosSpec::replay(); }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// imanav's codec alone: mean ns per sample to encode and to decode.
std::pair<double, double> codecNs(MessageType type, int count) {
  SampleBuffer buffer(type);
  const Message m = sampleOf(type);
  Message out = sampleOf(type);
  StreamEnvelope env{1, 0, StreamKind::Data, kNoWatermark, 0};
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    env.seq = static_cast<std::uint64_t>(i);
    encodeEnvelope(env, buffer.at(0));
    encodeMessage(m, buffer.at(0));
  }
  const auto t1 = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    if (!decodeEnvelope(buffer.at(0), env) || decodeMessage(type, buffer.at(0), out) != nullptr) {
      throw std::runtime_error("bench: a sample the codec wrote does not decode");
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  const auto ns = [count](auto d) { return std::chrono::duration<double, std::nano>(d).count() / count; };
  return {ns(t1 - t0), ns(t2 - t1)};
}

struct Received {
  std::vector<double> latency_us;
  double seconds = 0;  // first sample to END
  double take_ns = 0;  // mean next() per data sample (take test)
  std::uint64_t received = 0;
  std::uint64_t missing = 0;
};

Received receive(StreamReader& reader, bool latency) {
  Received run;
  StreamEvent e;
  Timestamp first = 0;
  const Timestamp start = now();
  while (reader.next(e, 20s)) {
    if (e.kind == StreamEvent::Kind::Data) {
      const Timestamp t = now();
      if (run.received++ == 0) first = t;
      if (latency) run.latency_us.push_back(static_cast<double>(t - header(e.message).t) * 1e-3);
    } else if (e.kind == StreamEvent::Kind::Gap) {
      run.missing += e.missing;
    } else if (e.kind == StreamEvent::Kind::End) {
      run.seconds = static_cast<double>(now() - first) * 1e-9;
      break;
    }
  }
  if (run.received > 0) run.take_ns = static_cast<double>(now() - start) / static_cast<double>(run.received);
  return run;
}

struct Test {
  std::string qos;   // replay | realtime
  int count = 0;
  double rate = 0;   // 0: as fast as the writer goes
  bool drain_after = false;  // take test: read only once the writer has exited (everything in the cache)
};

struct Outcome {
  Received run;
  double write_ns = 0;
};

Outcome runTest(Domain& domain, std::uint32_t domain_id, const std::string& config, MessageType type, const Test& t,
                int k) {
  const std::string topic = "imanav/bench_" + std::to_string(::getpid()) + "/" + std::to_string(k);
  const fs::path report = fs::temp_directory_path() / ("imanav-bench-" + std::to_string(::getpid()) + "-" + std::to_string(k));
  StreamReader reader(domain, topic, type, qosNamed(t.qos));
  const std::string exe = selfExe();
  std::vector<std::string> args = {exe,
                                   "bench",
                                   "--handover-publisher",
                                   topic,
                                   std::string(messageTypeName(type)),
                                   t.qos,
                                   std::to_string(t.count),
                                   std::to_string(t.rate),
                                   std::to_string(domain_id),
                                   config,
                                   report.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("bench: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  Outcome o;
  if (t.drain_after) {
    ::waitpid(pid, &status, 0);
    o.run = receive(reader, false);
  } else {
    o.run = receive(reader, true);
    ::waitpid(pid, &status, 0);
  }
  std::ifstream in(report);
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) || !(in >> o.write_ns)) {
    throw std::runtime_error("bench: the publisher process failed (" + describeStatus(status) + ")");
  }
  std::error_code ec;
  fs::remove(report, ec);
  return o;
}

}  // namespace

int runHandoverPublisher(const std::vector<std::string>& a) {
  if (a.size() != 8) throw std::invalid_argument("--handover-publisher takes 8 values");
  MessageType type;
  if (!parseMessageType(a[1], type)) throw std::invalid_argument("--handover-publisher: unknown type " + a[1]);
  const int count = std::atoi(a[3].c_str());
  const double rate = std::atof(a[4].c_str());
  Domain domain(static_cast<std::uint32_t>(std::atoi(a[5].c_str())), a[6]);
  StreamWriter writer(domain, a[0], type, qosNamed(a[2]), "bench/publisher");
  if (!writer.waitForReaders(1, 10s)) return 3;
  std::this_thread::sleep_for(300ms);  // let the reader's side of discovery settle too
  Message m = sampleOf(type);
  const auto period = rate > 0 ? std::chrono::nanoseconds(static_cast<long long>(1e9 / rate)) : 0ns;
  auto next = std::chrono::steady_clock::now();
  double write_ns = 0;
  for (int i = 0; i < count; ++i) {
    if (rate > 0) {
      next += period;
      std::this_thread::sleep_until(next);
    }
    header(m).seq = static_cast<std::uint64_t>(i);
    header(m).t = now();
    writer.write(m);
    write_ns += static_cast<double>(now() - header(m).t);
  }
  writer.close();
  if (!writer.waitForAcknowledgments(10s)) return 3;
  std::ofstream(a[7]) << (count > 0 ? write_ns / count : 0.0) << "\n";
  return kExitOk;
}

int runDdsHandoverBench(const HandoverOptions& o) {
  const auto domain_id = Domain::idFromEnvironment(1 + static_cast<std::uint32_t>(::getpid() % 200));
  const std::string config = Domain::defaultConfigPath();
  Domain domain(domain_id, config);
  if (!o.json) {
    std::printf("\nover DDS: two processes, domain %u, %s; %d samples at %.0f Hz, burst of %d\n", domain_id,
                config.c_str(), o.count, o.rate, o.burst);
    std::printf("%-12s %-9s %-11s %8s %8s %9s %9s %9s %12s\n", "type", "qos", "test", "samples", "missing", "p50_us",
                "p99_us", "max_us", "samples/s");
  }
  struct Phases {
    MessageType type;
    std::size_t bytes;
    double encode_ns, decode_ns, write_ns, write_burst_ns, take_ns, p50_us, p99_us;
  };
  std::vector<Phases> phases;
  int k = 0;
  for (const MessageType type : {MessageType::Imu, MessageType::Nav, MessageType::ErrorState}) {
    const auto [encode_ns, decode_ns] = codecNs(type, 100000);
    Phases p{type, SampleBuffer(type).sampleSize(), encode_ns, decode_ns, 0, 0, 0, 0, 0};
    for (const Test& t : {Test{"replay", o.count, o.rate, false}, Test{"realtime", o.count, o.rate, false},
                          Test{"replay", o.burst, 0, false}, Test{"replay", o.count, 0, true}}) {
      const Outcome r = runTest(domain, domain_id, config, type, t, k++);
      const bool burst = t.rate == 0 && !t.drain_after;
      const char* test = t.drain_after ? "take" : burst ? "throughput" : "latency";
      if (t.drain_after) {
        if (r.run.received != static_cast<std::uint64_t>(t.count)) {
          throw std::runtime_error("bench: the take test received " + std::to_string(r.run.received) + " of " +
                                   std::to_string(t.count) + " samples");
        }
        p.take_ns = r.run.take_ns;
        p.write_burst_ns = r.write_ns;
      } else if (!burst && t.qos == "replay") {
        p.write_ns = r.write_ns;
        p.p50_us = percentile(r.run.latency_us, 0.5);
        p.p99_us = percentile(r.run.latency_us, 0.99);
      }
      if (!o.json && !t.drain_after) {
        std::printf("%-12s %-9s %-11s %8llu %8llu %9.1f %9.1f %9.1f %12.0f\n", std::string(messageTypeName(type)).c_str(),
                    t.qos.c_str(), test, static_cast<unsigned long long>(r.run.received),
                    static_cast<unsigned long long>(r.run.missing), percentile(r.run.latency_us, 0.5),
                    percentile(r.run.latency_us, 0.99), percentile(r.run.latency_us, 1.0),
                    r.run.seconds > 0 ? static_cast<double>(r.run.received) / r.run.seconds : 0.0);
        std::fflush(stdout);
      }
    }
    phases.push_back(p);
  }
  if (!o.json) {
    std::printf("\nper message over DDS (replay QoS), us: codec encode + decode in one process; write in the writer "
                "(paced, and in a burst); take from a full cache; latency p50 at %.0f Hz; waiting = p50 - write - take\n",
                o.rate);
    std::printf("%-12s %7s %8s %8s %8s %8s %8s %8s %8s\n", "type", "bytes", "encode", "decode", "write", "write_b",
                "take", "p50", "waiting");
  }
  for (const Phases& p : phases) {
    const double waiting_us = p.p50_us - (p.write_ns + p.take_ns) * 1e-3;
    if (o.json) {
      std::printf("{\"handover\": \"dds\", \"type\": \"%s\", \"bytes\": %zu, \"encode_us\": %.3f, \"decode_us\": %.3f, "
                  "\"write_us\": %.3f, \"write_burst_us\": %.3f, \"take_us\": %.3f, \"latency_p50_us\": %.3f, "
                  "\"latency_p99_us\": %.3f, \"waiting_us\": %.3f}\n",
                  std::string(messageTypeName(p.type)).c_str(), p.bytes, p.encode_ns * 1e-3, p.decode_ns * 1e-3,
                  p.write_ns * 1e-3, p.write_burst_ns * 1e-3, p.take_ns * 1e-3, p.p50_us, p.p99_us, waiting_us);
    } else {
      std::printf("%-12s %7zu %8.2f %8.2f %8.1f %8.1f %8.1f %8.1f %8.1f\n", std::string(messageTypeName(p.type)).c_str(),
                  p.bytes, p.encode_ns * 1e-3, p.decode_ns * 1e-3, p.write_ns * 1e-3, p.write_burst_ns * 1e-3,
                  p.take_ns * 1e-3, p.p50_us, waiting_us);
    }
  }
  return kExitOk;
}

}  // namespace imanav::cli

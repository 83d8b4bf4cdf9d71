#pragma once
// `imanav bench --handover`, the DDS part: what one message costs to hand
// over between two processes on the loopback configuration, by phase.
// This process reads; it starts `imanav bench --handover-publisher` as the
// writer. Per message type (ImuSample, NavSolution, ErrorStateEstimate):
//   encode, decode: imanav's codec (envelope and payload to and from the
//     IDL struct), in this process, alone;
//   write: StreamWriter::write in the writer's process (the codec, Cyclone's
//     serialisation, the send to the socket), mean per sample;
//   take: StreamReader::next per sample from a reader cache that already
//     holds them all (Cyclone's take and deserialisation, the codec, the
//     reader's sequence bookkeeping), mean;
//   latency: N samples at HZ, each carrying its send time on the steady
//     clock (which both processes share), received time minus send time;
//   waiting: latency p50 - write - take, the rest of the way (Cyclone's
//     transport over loopback, its receive thread, the reader's wake-up);
// with the replay QoS (reliable, keep_all) of the paper deployments, and
// the realtime QoS (best_effort, keep_last 1) latency and a replay burst
// (throughput) as well.
#include <string>
#include <vector>

namespace imanav::cli {

struct HandoverOptions {
  int count = 2000;     // samples per latency test and per take test
  double rate = 1000;   // Hz of the latency tests
  int burst = 50000;    // samples of the throughput test
  bool json = false;
};

int runDdsHandoverBench(const HandoverOptions& o);

// The writer's side (`imanav bench --handover-publisher ARG...`): topic,
// type, qos, count, rate (0: as fast as possible), domain, config and a
// report file that receives the mean write() time in ns.
int runHandoverPublisher(const std::vector<std::string>& args);

}  // namespace imanav::cli

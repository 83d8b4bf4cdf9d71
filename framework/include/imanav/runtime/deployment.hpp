#pragma once
// A graph split over processes (docs/distributed.md): which nodes run in this
// process, and the links to the nodes that run elsewhere. The threaded
// executor drives the links; a transport (imanav::deploy::DdsTransport over
// Cyclone DDS) implements them. Node and plugin code does not change.
//
// Semantics carried across a link are those of an in-process connection:
// messages of one output channel in order, watermarks ("nothing at or before
// w follows") and the end of the stream, so a split graph delivers to every
// node exactly the input sequence of the single-process run.
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "imanav/runtime/graph.hpp"

namespace imanav {

// The process a node runs in: its `process:` key, "main" when absent.
std::string processOf(const NodeSpec& node);

// One output port of a node of this process, read by nodes in other
// processes: one ordered stream for all its channels, so that a consumer of
// the whole array port sees the in-process interleaving. When no other
// process reads the array port whole, each channel read elsewhere is a
// stream of its own instead, so a process receives only its channels.
class RemoteSink {
 public:
  virtual ~RemoteSink() = default;
  // A sink may hold the last message written until the next write(),
  // watermark() or close(), to send it with the watermark in one sample.
  virtual void write(const Message& m, int channel) = 0;
  virtual void watermark(Timestamp w) = 0;  // nothing at or before w follows
  virtual void close() = 0;                 // end of the stream
};

// One output port of a node in another process, as read here.
class RemoteSource {
 public:
  struct Event {
    // Refused: a sample dropped because it is malformed or not of this
    // link's producer (a foreign or rogue writer); counted, not delivered.
    enum class Kind { Data, Watermark, End, Lost, Gap, Refused };
    Kind kind = Kind::Data;
    Message message;
    Timestamp watermark = 0;
    int channel = 0;            // Data: the output channel
    std::uint64_t missing = 0;  // Gap: samples lost
    std::string text;           // Lost, Gap, Refused: what happened
  };
  virtual ~RemoteSource() = default;
  // The next event, waiting at most `timeout`; false on timeout.
  virtual bool next(Event& e, std::chrono::milliseconds timeout) = 0;
  // From now on `ready` is called, on a transport thread, whenever data
  // arrived for next() (which then has it without waiting). Called once,
  // before the first next(); `ready` must not block for long.
  virtual void listen(std::function<void()> ready) = 0;
  virtual std::string describe() const = 0;  // e.g. the topic
};

// Makes the links of one process, one per output port, or per channel of
// an array port (`channel` >= 0; -1: the whole port). `connection` is the
// first graph connection the link serves (its `qos:` and location);
// `readers` the number of other processes reading.
class Transport {
 public:
  virtual ~Transport() = default;
  virtual std::unique_ptr<RemoteSink> makeSink(const Graph& g, int node, int port, int channel,
                                               const ConnectionSpec& connection, int readers) = 0;
  virtual std::unique_ptr<RemoteSource> makeSource(const Graph& g, int node, int port, int channel,
                                                   const ConnectionSpec& connection) = 0;
  // After every link exists and before any data flows: wait until the other
  // processes are there (throws with the missing links on timeout).
  virtual void connect() = 0;
};

struct Deployment {
  std::string process = "main";
  Transport* transport = nullptr;
};

}  // namespace imanav

#pragma once
// The Cyclone DDS transport of split graphs (docs/distributed.md): every
// output port read in another process becomes one topic
// imanav/<graph>/<node>/<port> with one named writer (array ports: the
// channel travels in each sample), or, for an array port that no other
// process reads whole, a topic imanav/<graph>/<node>/<port>_<k> per channel
// read elsewhere; every crossing connection reads it with the connection's `qos:`
// (the replay preset when absent). Data, watermarks and the end of stream
// travel on the topic, so the threaded executor's lockstep works across
// processes as within one.
#include <memory>
#include <string>

#include "imanav/dds/domain.hpp"
#include "imanav/runtime/deployment.hpp"

namespace imanav::deploy {

struct DdsTransportOptions {
  std::string process = "main";
  std::string config_path;        // "" = Domain::defaultConfigPath() (configs/dds/loopback.xml)
  double connect_timeout_s = 30;  // for every writer to see its readers
};

class DdsTransport final : public Transport {
 public:
  // Domain id from $IMANAV_DDS_DOMAIN (default 0).
  explicit DdsTransport(DdsTransportOptions options);
  ~DdsTransport() override;

  std::unique_ptr<RemoteSink> makeSink(const Graph& g, int node, int port, int channel,
                                       const ConnectionSpec& connection, int readers) override;
  std::unique_ptr<RemoteSource> makeSource(const Graph& g, int node, int port, int channel,
                                           const ConnectionSpec& connection) override;
  void connect() override;

  // The topic of output port (node, port) of `g`, or of its channel
  // `channel` (>= 0).
  static std::string topicOf(const Graph& g, int node, int port, int channel = -1);

 private:
  struct Pending;
  DdsTransportOptions options_;
  std::unique_ptr<dds::Domain> domain_;
  std::vector<std::unique_ptr<Pending>> pending_;  // writers waiting for their readers
};

}  // namespace imanav::deploy

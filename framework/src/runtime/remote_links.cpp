#include "remote_links.hpp"

#include <chrono>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace imanav::detail {

namespace {

constexpr Timestamp kEnd = std::numeric_limits<Timestamp>::max();

// The routes of one output port of a node that lead into this process, or
// out of it: per channel, and those of the whole port.
struct PortRoutes {
  int port = 0;
  std::vector<std::vector<Route>> by_channel;
  std::vector<Route> every_channel;
  bool empty() const {
    if (!every_channel.empty()) return false;
    for (const auto& c : by_channel)
      if (!c.empty()) return false;
    return true;
  }
  const Route& first() const {
    if (!every_channel.empty()) return every_channel.front();
    for (const auto& c : by_channel)
      if (!c.empty()) return c.front();
    throw std::logic_error("PortRoutes::first on an empty set");
  }
};

std::vector<PortRoutes> portsInto(const Graph& g, int i, const std::vector<bool>& local, bool into_local) {
  std::vector<PortRoutes> out;
  const NodeInstance& n = g.nodes()[i];
  auto wanted = [&](const Route& r) { return local[static_cast<std::size_t>(r.node)] == into_local; };
  for (std::size_t p = 0; p < n.outputs.size(); ++p) {
    PortRoutes pr;
    pr.port = static_cast<int>(p);
    const auto& o = n.outputs[p];
    pr.by_channel.resize(o.by_channel.size());
    for (std::size_t k = 0; k < o.by_channel.size(); ++k)
      for (const Route& r : o.by_channel[k])
        if (wanted(r)) pr.by_channel[k].push_back(r);
    for (const Route& r : o.every_channel)
      if (wanted(r)) pr.every_channel.push_back(r);
    if (!pr.empty()) out.push_back(std::move(pr));
  }
  return out;
}

// Whether the links of output `port` of node i carry a channel each: it is an
// array port that no process but its producer's reads whole. Both ends
// decide from the whole graph, so they agree on the topics.
bool readByChannel(const Graph& g, int i, int port) {
  const NodeInstance& n = g.nodes()[static_cast<std::size_t>(i)];
  int index = 0;
  bool multi = false;
  for (const auto& p : n.plugin->ports) {
    if (p.direction != PortDirection::Output) continue;
    if (index++ == port) multi = p.multi;
  }
  if (!multi) return false;
  const auto& out = n.outputs[static_cast<std::size_t>(port)];
  const std::string home = processOf(n.spec);
  for (const Route& r : out.every_channel)
    if (processOf(g.nodes()[static_cast<std::size_t>(r.node)].spec) != home) return false;
  return true;
}

}  // namespace

void RemoteLinks::open(const Graph& g, const Deployment* deployment, const std::vector<bool>& local) {
  done_ = false;
  listen_error_ = nullptr;
  stats_.clear();
  sinks_.clear();
  sinks_.resize(g.nodes().size());
  sources_.clear();
  if (!deployment) return;
  if (!deployment->transport) throw RuntimeFault("a split graph needs a transport (Deployment::transport)");
  for (int i = 0; i < static_cast<int>(g.nodes().size()); ++i) {
    const bool here = local[static_cast<std::size_t>(i)];
    for (PortRoutes& pr : portsInto(g, i, local, !here)) {
      const auto connection = [&](const Route& r) -> const ConnectionSpec& {
        return g.connections()[static_cast<std::size_t>(r.connection)];
      };
      const bool per_channel = readByChannel(g, i, pr.port);
      if (here) {
        // One sink for the port, or one per channel read elsewhere.
        auto add = [&](int channel, const std::vector<int>& channels, bool all) {
          std::set<std::string> readers;
          SinkLink l;
          l.port = pr.port;
          l.all_channels = all;
          l.channels = channels;
          if (all)
            for (const Route& r : pr.every_channel) readers.insert(processOf(g.nodes()[r.node].spec));
          for (int k : channels)
            for (const Route& r : pr.by_channel[static_cast<std::size_t>(k)]) readers.insert(processOf(g.nodes()[r.node].spec));
          const Route& first = all && !pr.every_channel.empty() ? pr.every_channel.front()
                                                                : pr.by_channel[static_cast<std::size_t>(channels.front())].front();
          l.sink = deployment->transport->makeSink(g, i, pr.port, channel, connection(first),
                                                   static_cast<int>(readers.size()));
          sinks_[static_cast<std::size_t>(i)].push_back(std::move(l));
        };
        std::vector<int> channels;
        for (std::size_t k = 0; k < pr.by_channel.size(); ++k)
          if (!pr.by_channel[k].empty()) channels.push_back(static_cast<int>(k));
        if (per_channel) {
          for (int k : channels) add(k, {k}, false);
        } else {
          add(-1, channels, !pr.every_channel.empty());
        }
      } else {
        auto add = [&](int channel, std::vector<std::vector<Route>> by_channel, std::vector<Route> every_channel) {
          PortRoutes routes;
          routes.by_channel = by_channel;
          routes.every_channel = every_channel;
          auto source = deployment->transport->makeSource(g, i, pr.port, channel, connection(routes.first()));
          SourceLink& l = sources_.emplace_back();
          l.node = i;
          l.log = g.nodes()[i].context.log;
          l.source = std::move(source);
          l.by_channel = std::move(by_channel);
          l.every_channel = std::move(every_channel);
        };
        if (per_channel) {
          for (std::size_t k = 0; k < pr.by_channel.size(); ++k) {
            if (pr.by_channel[k].empty()) continue;
            std::vector<std::vector<Route>> only(pr.by_channel.size());
            only[k] = pr.by_channel[k];
            add(static_cast<int>(k), std::move(only), {});
          }
        } else {
          add(-1, std::move(pr.by_channel), std::move(pr.every_channel));
        }
      }
    }
  }
  stats_.assign(sources_.size(), RunStats{});
  deployment->transport->connect();
}

void RemoteLinks::close() {
  sources_.clear();
  sinks_.clear();
}

void RemoteLinks::stop() {
  std::lock_guard lock(poll_mutex_);
  done_ = true;
  poll_.notify_all();
}

void RemoteLinks::publish(int node, Timestamp w, bool close) {
  if (sinks_.empty()) return;
  for (SinkLink& l : sinks_[static_cast<std::size_t>(node)]) {
    if (close) {
      l.watermark_pending = false;  // the end says more
      l.sink->close();
    } else if (w > l.watermark) {
      l.watermark = w;
      l.watermark_pending = true;
    }
  }
}

void RemoteLinks::publishPort(int node, int port, Timestamp w) {
  if (sinks_.empty()) return;
  for (SinkLink& l : sinks_[static_cast<std::size_t>(node)]) {
    if (l.port != port || w <= l.watermark) continue;
    l.watermark = w;
    l.watermark_pending = true;
  }
}

void RemoteLinks::flush(int node) {
  if (sinks_.empty()) return;
  for (SinkLink& l : sinks_[static_cast<std::size_t>(node)]) {
    if (!l.watermark_pending) continue;
    l.watermark_pending = false;
    l.sink->watermark(l.watermark);
  }
}

void RemoteLinks::runSources(LocalInputs& inputs) {
  for (std::size_t k = 0; k < sources_.size(); ++k) {
    sources_[k].source->listen([this, k, &inputs] {
      try {
        drain(k, inputs);
      } catch (...) {
        std::lock_guard lock(poll_mutex_);
        if (!listen_error_) listen_error_ = std::current_exception();
        poll_.notify_all();
      }
    });
  }
  std::unique_lock lock(poll_mutex_);
  while (!inputs.shouldAbort() && !done_) {
    if (listen_error_) std::rethrow_exception(listen_error_);
    lock.unlock();
    bool all_ended = true;
    for (std::size_t k = 0; k < sources_.size(); ++k) {
      drain(k, inputs);
      if (!sources_[k].ended) all_ended = false;
    }
    lock.lock();
    if (all_ended) break;
    poll_.wait_for(lock, std::chrono::milliseconds(100), [&] { return done_ || listen_error_; });
  }
  if (listen_error_) std::rethrow_exception(listen_error_);
}

void RemoteLinks::drain(std::size_t k, LocalInputs& inputs) {
  SourceLink& link = sources_[k];
  RunStats& stats = stats_[k];
  std::lock_guard lock(link.mutex);
  for (;;) {
    if (!link.held) {
      if (link.ended || done_ || inputs.shouldAbort() || !link.source->next(link.event, std::chrono::milliseconds(0)))
        return;
      link.held = true;
    }
    if (handle(link, link.event, inputs, stats)) {
      link.held = false;
      link.stalled.store(false);
      continue;
    }
    // No room: say so, then look once more, so that a consumer which took
    // from the queue in between, before it could see the stall, is not missed.
    if (link.stalled.load()) {
      forRoutes(link, -1, [&](const Route& r) { inputs.held(r); });
      return;
    }
    link.stalled.store(true);
  }
}

bool RemoteLinks::handle(SourceLink& link, RemoteSource::Event& e, LocalInputs& inputs, RunStats& stats) {
  const auto& log = link.log;
  // A flood of refused samples (a rogue writer) is counted, and only its
  // first few are logged.
  constexpr std::uint64_t kRefusedLogged = 5;
  switch (e.kind) {
    case RemoteSource::Event::Kind::Data:
      if (link.lost) link.lost = !resume(link, header(e.message).t, inputs);
      if (!link.lost) {
        // The routes' queues are filled by this source alone: room found stays.
        bool room = true;
        forRoutes(link, e.channel, [&](const Route& r) { room = room && inputs.hasRoom(r); });
        if (!room) return false;
        forRoutes(link, e.channel, [&](const Route& r) { inputs.push(r, e.message, stats); });
      }
      break;
    case RemoteSource::Event::Kind::Watermark:
      if (!link.lost) forRoutes(link, -1, [&](const Route& r) { inputs.advance(r, e.watermark, false, false); });
      break;
    case RemoteSource::Event::Kind::End:
      forRoutes(link, -1, [&](const Route& r) { inputs.advance(r, kEnd, true, false); });
      link.ended = true;
      break;
    case RemoteSource::Event::Kind::Lost:
      ++stats.remote_lost;
      log->warn("{}: producer lost ({}); its consumers here go on without it", link.source->describe(), e.text);
      forRoutes(link, -1, [&](const Route& r) { inputs.advance(r, kEnd, true, true); });
      link.lost = true;
      break;
    case RemoteSource::Event::Kind::Gap:
      stats.remote_gaps += e.missing;
      log->warn("{}: {} samples missing ({})", link.source->describe(), e.missing, e.text);
      break;
    case RemoteSource::Event::Kind::Refused:
      ++stats.remote_refused;
      if (++link.refused <= kRefusedLogged) {
        log->warn("{}: sample refused ({}){}", link.source->describe(), e.text,
                  link.refused == kRefusedLogged ? "; further refused samples on this link are counted, not logged"
                                                 : "");
      }
      break;
  }
  return true;
}

// A lost producer came back. Its messages can only continue after what
// each consumer has already promised downstream; returns false (and the
// message is dropped) while it is not there yet.
bool RemoteLinks::resume(SourceLink& link, Timestamp t, LocalInputs& inputs) {
  const auto& log = link.log;
  bool ready = true;
  forRoutes(link, -1, [&](const Route& r) {
    if (!inputs.canResume(r, t)) ready = false;
  });
  if (!ready) return false;
  forRoutes(link, -1, [&](const Route& r) { inputs.reopen(r); });
  log->warn("{}: producer back at {:.3f} s; its consumers take it up again", link.source->describe(), toSeconds(t));
  return true;
}

}  // namespace imanav::detail

namespace imanav {

std::string processOf(const NodeSpec& node) { return node.process.empty() ? "main" : node.process; }

}  // namespace imanav

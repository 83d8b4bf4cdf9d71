// Source plugin `csv_replay`: replays recorded data (an imanav dataset, a
// user IMU CSV, KF-GINS or RTKLIB files) on the same ports as sim_ima.
// Per epoch: every IMU sample of that time in IMU order, then truth, then
// GNSS, exactly as sim_ima emits them, so a saved simulation replays into
// bit-identical downstream results.
#include <cstdio>
#include <optional>
#include <string>

#include "imanav/base/config_error.hpp"
#include "imanav/runtime/plugin.hpp"
#include "replay_streams.hpp"

namespace {

using imanav::Timestamp;
namespace nav = imanav::nav;

class CsvReplay final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override {
    log_ = ctx.log;
    imu_port_ = ctx.outputPort("imu");
    gnss_port_ = ctx.outputPort("gnss");
    truth_port_ = ctx.outputPort("truth");
    truth_imu_port_ = ctx.outputPort("truth_imu");
    streams_ = imanav::sources::openReplayStreams(ctx);
    id_ = ctx.id;
    gnss_where_ = ctx.params.where("gnss_path");
    max_start_offset_ = imanav::fromSeconds(ctx.params.real("max_start_offset"));
    if (ctx.params.has("start_s")) start_ = imanav::fromSeconds(ctx.params.real("start_s"));
    if (ctx.params.has("end_s")) end_ = imanav::fromSeconds(ctx.params.real("end_s"));
    if (start_ && end_ && *end_ <= *start_) {
      throw imanav::ConfigError(ctx.params.where("end_s"), "node '" + ctx.id + "': end_s must be after start_s");
    }
  }

  int outputChannels(int port) const override { return port == imu_port_ ? streams_.imu_count : -1; }

  void start() override {
    imu_seq_ = truth_seq_ = gnss_seq_ = skipped_ = 0;
    if (streams_.imu) nextImu();
    if (streams_.truth) nextTruth();
    if (streams_.gnss) nextGnss();
    if (skipped_ > 0) log_->info("{} records before start_s skipped", skipped_);
    checkTimeBases();
  }

  bool live() const override { return false; }  // replay: never waits for data

  std::optional<Timestamp> nextTime() override {
    std::optional<Timestamp> t;
    auto earliest = [&t](Timestamp v) { if (!t || v < *t) t = v; };
    if (imu_) earliest(imu_->t);
    if (truth_) earliest(truth_->nav.t);
    if (gnss_) earliest(gnss_->t);
    return t;
  }

  void emitNext(imanav::Output& out) override {
    const Timestamp t = *nextTime();
    if (imu_ && imu_->t == t) ++imu_epochs_;
    while (imu_ && imu_->t == t) {
      imanav::ImuSample s;
      s.header = {t, imu_seq_};
      s.imu_index = static_cast<std::uint32_t>(imu_->imu_index);
      s.specific_force = imu_->accel;
      s.angular_rate = imu_->gyro;
      out.emit(imu_port_, imanav::Message(s), imu_->imu_index);
      nextImu();
      if (!imu_ || imu_->t != t) ++imu_seq_;
    }
    if (truth_ && truth_->nav.t == t) {
      imanav::NavSolution n;
      n.header = {t, truth_seq_};
      n.producer = "truth";
      n.q_nb = truth_->nav.q_nb;
      n.vel_enu = truth_->nav.vel_enu;
      n.llh = truth_->nav.llh;
      n.flags = imanav::kNavTruth | (streams_.truth_attitude ? imanav::kNavHasAttitude : 0u) |
                (streams_.truth_velocity ? 0u : imanav::kNavNoVelocity);
      out.emit(truth_port_, imanav::Message(n));
      if (streams_.truth_imu) {
        imanav::ImuSample ideal;
        ideal.header = {t, truth_seq_};
        ideal.specific_force = truth_->f_b;
        ideal.angular_rate = truth_->w_ib_b;
        out.emit(truth_imu_port_, imanav::Message(ideal));
      }
      ++truth_seq_;
      nextTruth();
    }
    if (gnss_ && gnss_->t == t) {
      imanav::GnssFix g;
      g.header = {t, gnss_seq_++};
      g.llh = gnss_->llh;
      g.vel_enu = gnss_->vel_enu;
      g.pos_std_enu = gnss_->pos_std_enu;
      g.vel_std_enu = gnss_->vel_std_enu;
      g.valid = gnss_->valid;
      g.has_velocity = gnss_->has_velocity;
      out.emit(gnss_port_, imanav::Message(g));
      nextGnss();
    }
  }

  void finish() override {
    log_->info("replayed {} IMU epochs ({} IMUs), {} truth records, {} GNSS fixes", imu_epochs_, streams_.imu_count,
               truth_seq_, gnss_seq_);
  }

 private:
  // IMU and GNSS of one recording start within max_start_offset of each
  // other; farther apart, one of them is on another time base (a time
  // offset, epoch or week missing or wrong) and no filter could align them.
  void checkTimeBases() const {
    if (!imu_ || !gnss_ || max_start_offset_ <= 0) return;
    const Timestamp apart = imu_->t > gnss_->t ? imu_->t - gnss_->t : gnss_->t - imu_->t;
    if (apart <= max_start_offset_) return;
    char text[256];
    std::snprintf(text, sizeof text,
                  "node '%s': the first IMU sample is at %.6g s and the first GNSS fix at %.6g s, %.3g s apart "
                  "(more than max_start_offset %.6g s)",
                  id_.c_str(), imanav::toSeconds(imu_->t), imanav::toSeconds(gnss_->t), imanav::toSeconds(apart),
                  imanav::toSeconds(max_start_offset_));
    throw imanav::ConfigError(gnss_where_, text,
                              "the two files are on different time bases: check the IMU options' time_offset_s and "
                              "time_unit, epoch_s and gps_week (docs/data-formats.md)");
  }

  // The replay window [start_s, end_s]: records before it are read and
  // skipped, the first record after it ends the stream.
  bool before(Timestamp t) { return start_ && t < *start_ && ++skipped_ > 0; }
  bool after(Timestamp t) const { return end_ && t > *end_; }
  template <class Record, class Read, class TimeOf>
  void advance(std::optional<Record>& slot, Read&& read, TimeOf&& time_of) {
    do slot = read();
    while (slot && before(time_of(*slot)));
    if (slot && after(time_of(*slot))) slot.reset();
  }
  void nextImu() { advance(imu_, [this] { return streams_.imu->next(); }, [](const auto& m) { return m.t; }); }
  void nextTruth() { advance(truth_, streams_.truth, [](const auto& s) { return s.nav.t; }); }
  void nextGnss() { advance(gnss_, streams_.gnss, [](const auto& g) { return g.t; }); }

  std::shared_ptr<spdlog::logger> log_;
  std::string id_;
  imanav::SourceLocation gnss_where_;
  Timestamp max_start_offset_ = 0;
  imanav::sources::ReplayStreams streams_;
  std::optional<Timestamp> start_, end_;
  std::uint64_t skipped_ = 0;
  std::optional<nav::ImuMeasurement> imu_;
  std::optional<nav::TruthSample> truth_;
  std::optional<nav::GnssMeasurement> gnss_;
  std::uint64_t imu_seq_ = 0, truth_seq_ = 0, gnss_seq_ = 0, imu_epochs_ = 0;
  int imu_port_ = 0, gnss_port_ = 1, truth_port_ = 2, truth_imu_port_ = 3;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "csv_replay";
  d.kind = imanav::PluginKind::Source;
  d.version = "1.0.0";
  d.summary = "Replays recorded IMU/GNSS/truth files (imanav dataset, IMU CSV, KF-GINS, RTKLIB) with streaming readers";
  auto& s = d.params;
  s.text("format").def(std::string("dataset")).oneOf({"dataset", "imu_csv", "kfgins", "rtklib"})
      .help("dataset: imanav folder; imu_csv: user CSV described by an options YAML; kfgins: KF-GINS IMU file; rtklib: .pos GNSS only");
  s.text("path").req().help("dataset folder, KF-GINS IMU file, .pos file, or (imu_csv) the ImuCsvOptions YAML naming the data files");
  s.text("gnss_path").def(std::string()).help("GNSS file to replay alongside the IMU data (format: gnss_format)");
  s.text("gnss_format").def(std::string("auto")).oneOf({"auto", "dataset", "kfgins", "rtklib"})
      .help("format of gnss_path; auto: kfgins for format kfgins, dataset for dataset, else rtklib");
  s.integer("imu_count").def(std::int64_t{0}).in(0, 4096).help("dataset: replay the first N IMUs; 0 = meta.yaml's imu_count");
  s.real("kfgins_imu_rate_hz").si("Hz").def(0.0).in(0, 10000)
      .help("KF-GINS nominal IMU rate (imudatarate); 0: from the data's first interval (its first sample only starts the increments)");
  s.text("reference_path").def(std::string())
      .help("a reference trajectory replayed on `truth`, in the replay's time: KF-GINS navresult (epoch_s), RTKLIB .pos (gps_week, epoch_s) or an imanav truth.csv; empty: none");
  s.text("reference_format").def(std::string("kfgins_nav")).oneOf({"kfgins_nav", "rtklib", "imanav_truth"})
      .help("format of reference_path; rtklib: no attitude (not scored), velocity scored only if the file has its columns; "
            "imanav_truth: a dataset's truth.csv (docs/data-formats.md)");
  s.integers("reference_quality").def(std::vector<std::int64_t>{1}).in(1, 6)
      .help("rtklib reference: the Q flags kept (1 fix, 2 float, ..., 6 ppp); other records are skipped");
  s.real("max_start_offset").si("s").def(86400.0).atLeast(0)
      .help("the first IMU sample and the first GNSS fix at most this far apart, else the files are on different time bases (an error); 0: no check");
  s.real("start_s").si("s").help("replay from this time (after epoch_s); unset: from the first record");
  s.real("end_s").si("s").help("replay up to this time (after epoch_s); unset: to the end of the files");
  s.real("epoch_s").si("s").def(0.0).help("GPS seconds of week that become t = 0: KF-GINS files; RTKLIB files when gps_week is set");
  s.integer("gps_week").def(std::int64_t{-1}).in(-1, 9999)
      .help("RTKLIB: GPS week of the time that becomes t = 0 (with epoch_s); -1: t = 0 at the first record");
  d.ports = {
      imanav::PortSpec::outputs("imu", imanav::MessageType::Imu, "recorded samples, channel k = IMU k"),
      imanav::PortSpec::output("gnss", imanav::MessageType::Gnss, "recorded GNSS fixes"),
      imanav::PortSpec::output("truth", imanav::MessageType::Nav, "dataset truth.csv states or the reference_path trajectory (producer truth), if any"),
      imanav::PortSpec::output("truth_imu", imanav::MessageType::Imu, "dataset truth.csv f_b and w_ib_b, if any"),
  };
  d.create_node = [] { return std::make_unique<CsvReplay>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

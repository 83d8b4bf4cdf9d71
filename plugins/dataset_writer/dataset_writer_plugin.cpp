// Sink plugin `dataset_writer`: records IMU samples, GNSS fixes and truth as
// an imanav dataset folder (io::DatasetWriter, docs/data-formats.md).
#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include "imanav/io/dataset.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace fs = std::filesystem;
namespace io = imanav::io;
using imanav::Timestamp;

// Messages held back at most while waiting for the first IMU epoch (a
// GNSS-only stream never completes one).
constexpr std::size_t kMaxHeld = 4096;

// Nominal rate from the first interval of a stream (0 while unknown).
struct RateProbe {
  std::optional<Timestamp> first;
  double rate = 0.0;
  void see(Timestamp t) {
    if (!first) first = t;
    else if (rate == 0.0 && t > *first) rate = 1e9 / static_cast<double>(t - *first);
  }
};

class DatasetWriterNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    log_ = ctx.log;
    imu_port_ = ctx.inputPort("imu");
    gnss_port_ = ctx.inputPort("gnss");
    truth_imu_port_ = ctx.inputPort("truth_imu");
    truth_port_ = ctx.inputPort("truth");
    const fs::path dir = p.text("dir");
    if (dir.is_absolute()) folder_ = dir;
    else if (!ctx.output_dir.empty()) folder_ = fs::path(ctx.output_dir) / dir;
    imu_count_ = static_cast<int>(p.integer("imu_count"));
    imu_rate_ = p.real("imu_rate_hz");
    gnss_rate_ = p.real("gnss_rate_hz");
    description_ = p.text("description");
  }

  void start() override {
    if (folder_.empty()) log_->warn("no output directory (run with --out DIR): nothing is written");
    writer_.reset();
    pending_.clear();
    first_imu_t_.reset();
    imu_probe_ = gnss_probe_ = RateProbe{};
    ideal_.reset();
  }

  void process(const imanav::Input& in, imanav::Output&) override {
    if (folder_.empty()) return;
    if (!writer_) {
      // Without imu_count everything up to the first IMU epoch is held back
      // until that epoch is complete; its IMU indices give the array size.
      if (imu_count_ > 0) {
        open(imu_count_);
      } else {
        if (!first_imu_t_ && in.port == imu_port_) first_imu_t_ = in.time();
        if ((!first_imu_t_ || in.time() == *first_imu_t_) && pending_.size() < kMaxHeld) {
          pending_.push_back({in.port, in.message});
          return;
        }
        openFromPending();
      }
    }
    write(in.port, in.message);
  }

  void finish() override {
    if (folder_.empty()) return;
    if (!writer_ && !pending_.empty()) openFromPending();
    if (!writer_) open(imu_count_ > 0 ? imu_count_ : 1);
    closeWriter();
    meta_.imu_rate_hz = imu_rate_ > 0 ? imu_rate_ : imu_probe_.rate;
    meta_.gnss_rate_hz = gnss_rate_ > 0 ? gnss_rate_ : gnss_probe_.rate;
    io::writeDatasetMeta(io::datasetMetaFile(folder_), meta_);
    log_->info("dataset of {} IMUs written to {}", meta_.imu_count, folder_.string());
  }

  void stop() override {
    try {
      closeWriter();
    } catch (const std::exception& e) {
      log_->error("{}", e.what());
    }
  }

 private:
  struct Held {
    int port;
    imanav::Message message;
  };

  void closeWriter() {
    if (!writer_) return;
    try {
      writer_->close();
    } catch (...) {
      writer_.reset();
      throw;
    }
    writer_.reset();
  }

  void openFromPending() {
    int count = 0;
    for (const auto& h : pending_) {
      if (h.port == imu_port_) count = std::max(count, static_cast<int>(std::get<imanav::ImuSample>(h.message).imu_index) + 1);
    }
    open(std::max(count, 1));
    for (const auto& h : pending_) write(h.port, h.message);
    pending_.clear();
  }

  void open(int count) {
    meta_ = io::DatasetMeta{};
    meta_.imu_count = count;
    meta_.imu_rate_hz = imu_rate_;
    meta_.gnss_rate_hz = gnss_rate_;
    meta_.description = description_;
    writer_.emplace(folder_, meta_);
  }

  void write(int port, const imanav::Message& message) {
    if (port == imu_port_) {
      const auto& s = std::get<imanav::ImuSample>(message);
      if (static_cast<int>(s.imu_index) >= meta_.imu_count) {
        throw std::runtime_error("dataset_writer: IMU sample with imu_index " + std::to_string(s.imu_index) +
                                 " but the dataset has " + std::to_string(meta_.imu_count) +
                                 " IMUs (set the imu_count parameter when the first epoch is incomplete)");
      }
      const imanav::nav::ImuMeasurement m = imanav::nodes::toMeasurement(s);
      if (m.imu_index == 0) imu_probe_.see(m.t);
      writer_->write(m);
    } else if (port == gnss_port_) {
      const imanav::nav::GnssMeasurement m = imanav::nodes::toMeasurement(std::get<imanav::GnssFix>(message));
      gnss_probe_.see(m.t);
      writer_->write(m);
    } else if (port == truth_imu_port_) {
      ideal_ = std::get<imanav::ImuSample>(message);
    } else if (port == truth_port_) {
      const auto& n = std::get<imanav::NavSolution>(message);
      imanav::nav::TruthSample s;
      s.nav = imanav::nodes::toState(n);
      if (ideal_ && ideal_->header.t == n.header.t) {
        s.f_b = ideal_->specific_force;
        s.w_ib_b = ideal_->angular_rate;
      }
      writer_->write(s);
    }
  }

  std::shared_ptr<spdlog::logger> log_;
  int imu_port_ = 0, gnss_port_ = 1, truth_imu_port_ = 2, truth_port_ = 3;
  fs::path folder_;
  int imu_count_ = 0;
  double imu_rate_ = 0.0, gnss_rate_ = 0.0;
  std::string description_;
  io::DatasetMeta meta_;
  std::optional<io::DatasetWriter> writer_;
  std::vector<Held> pending_;
  std::optional<Timestamp> first_imu_t_;
  std::optional<imanav::ImuSample> ideal_;
  RateProbe imu_probe_, gnss_probe_;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "dataset_writer";
  d.kind = imanav::PluginKind::Sink;
  d.version = "1.0.0";
  d.summary = "Writes IMU, GNSS and truth streams as an imanav dataset folder";
  auto& s = d.params;
  s.text("dir").def(std::string("dataset")).help("dataset folder, relative to the run's output directory (or absolute)");
  s.integer("imu_count").def(std::int64_t{0}).in(0, 4096).help("IMUs of the dataset; 0 = the IMU indices of the first epoch");
  s.real("imu_rate_hz").si("Hz").def(0.0).atLeast(0).help("meta.yaml imu_rate_hz; 0 = from the first IMU interval");
  s.real("gnss_rate_hz").si("Hz").def(0.0).atLeast(0).help("meta.yaml gnss_rate_hz; 0 = from the first GNSS interval");
  s.text("description").def(std::string()).help("meta.yaml description");
  // truth_imu precedes truth so that at one epoch the ideal IMU output is
  // there when the truth state arrives (executors deliver in port order).
  d.ports = {
      imanav::PortSpec::inputs("imu", imanav::MessageType::Imu, "samples of every IMU (imu_index selects the file)"),
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes -> gnss.csv", false),
      imanav::PortSpec::input("truth_imu", imanav::MessageType::Imu, "error-free f_b, w_ib_b for truth.csv (else 0)", false),
      imanav::PortSpec::input("truth", imanav::MessageType::Nav, "true states -> truth.csv", false),
  };
  d.create_node = [] { return std::make_unique<DatasetWriterNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

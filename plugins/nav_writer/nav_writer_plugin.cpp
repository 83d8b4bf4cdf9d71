// Sink plugin `nav_writer`: the navigation solutions it receives, in one of
// three formats (docs/sources.md): csv, one file per producer,
// <output_dir>/<producer>.csv; kfgins_nav, a KF-GINS navigation result
// (navresult.nav); rtklib_pos, an RTKLIB .pos file (navresult.pos). The
// single-file formats take one producer.
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "imanav/base/config_error.hpp"
#include "imanav/io/gps_time.hpp"
#include "imanav/nodes/solution_guard.hpp"
#include "imanav/runtime/plugin.hpp"
#include "nav_file.hpp"

namespace {

namespace fs = std::filesystem;
namespace nw = imanav::nav_writer;

// Producer names become file names: anything but letters, digits, '_', '-'
// and '.' is replaced by '_'.
std::string fileNameOf(const std::string& producer) {
  std::string out = producer.empty() ? std::string("unnamed") : producer;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) c = '_';
  }
  return out + ".csv";
}

class NavWriter final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    log_ = ctx.log;
    dir_ = ctx.output_dir;
    format_ = p.text("format");
    producer_ = p.text("producer");
    const fs::path file = p.text("file");
    if (format_ == "csv") {
      if (!file.empty()) {
        throw imanav::ConfigError(p.where("file"), "node '" + id_ + "': format csv writes one file per producer, <producer>.csv",
                                  "remove file, or choose format kfgins_nav or rtklib_pos");
      }
      return;
    }
    const fs::path name = file.empty() ? fs::path(format_ == "kfgins_nav" ? "navresult.nav" : "navresult.pos") : file;
    if (name.is_absolute()) path_ = name.string();
    else if (!dir_.empty()) path_ = (fs::path(dir_) / name).string();
    epoch_gps_ = imanav::io::gpsTimeFromWeekSeconds(p.integer("gps_week"), imanav::fromSeconds(p.real("epoch_s")));
    rtklib_.writer.time_format = p.text("pos_time_format") == "week" ? imanav::io::RtklibTimeFormat::WeekSeconds
                                                                    : imanav::io::RtklibTimeFormat::Calendar;
    rtklib_.writer.time_decimals = static_cast<int>(p.integer("pos_time_decimals"));
    rtklib_.writer.velocity = p.flag("pos_velocity");
    rtklib_.writer.epoch_gps = epoch_gps_;
    rtklib_.writer.program = "imanav nav_writer (node " + id_ + ")";
    rtklib_.quality = static_cast<int>(p.integer("pos_quality"));
    rtklib_.writer.comments = {
        "Q: " + std::to_string(rtklib_.quality) + " for every solution (parameter pos_quality); ns, age, ratio: 0",
        "sdn..sdun, sdvn..sdvun: 1-sigma from the solution covariance; 0 for a solution without one"};
  }

  void start() override {
    if (format_ == "csv" ? dir_.empty() : path_.empty()) {
      log_->warn("no output directory (run with --out DIR): nothing is written");
    }
  }

  void process(const imanav::Input& in, imanav::Output&) override {
    const auto& n = in.as<imanav::NavSolution>();
    if (!producer_.empty() && n.producer.view() != producer_) return;
    imanav::nodes::requirePlausible(n, n.producer.view(), imanav::nodes::SolutionCheck::kFinite);
    if (format_ == "csv") {
      if (dir_.empty()) return;
      auto it = files_.find(n.producer.view());
      if (it == files_.end()) {
        const std::string name(n.producer.view());
        it = files_.emplace(name, nw::openCsvFile(dir_ + "/" + fileNameOf(name))).first;
      }
      it->second->write(n);
      return;
    }
    if (path_.empty()) return;
    if (!single_) {
      owner_ = std::string(n.producer.view());
      single_ = format_ == "kfgins_nav" ? nw::openKfGinsFile(path_, epoch_gps_) : nw::openRtklibFile(path_, rtklib_);
    } else if (n.producer.view() != owner_) {
      throw std::runtime_error("node '" + id_ + "': format " + format_ + " writes the solutions of one producer to " +
                               path_ + ", got '" + std::string(n.producer.view()) + "' after '" + owner_ +
                               "'; set producer: NAME, or use one nav_writer per producer");
    }
    single_->write(n);
  }

  void finish() override { closeAll(); }
  void stop() override {
    try {
      closeAll();
    } catch (const std::exception& e) {
      log_->error("{}", e.what());
    }
  }

 private:
  void closeAll() {
    for (auto& [producer, file] : files_) {
      if (!file) continue;
      log_->info("{}: {} rows", producer, file->rows());
      auto closing = std::move(file);
      closing->close();
    }
    if (single_) {
      auto closing = std::move(single_);
      closing->close();
      log_->info("{}: {} rows of {} to {}", owner_, closing->rows(), format_, path_);
      if (closing->replaced() > 0) {
        log_->info("{}: {} solutions replaced by a later one of the same time (one record per time)", owner_,
                   closing->replaced());
      }
    }
  }

  std::string id_;
  std::string dir_;
  std::string format_;
  std::string producer_;
  std::string path_;
  std::string owner_;
  imanav::Timestamp epoch_gps_ = 0;
  nw::RtklibFileOptions rtklib_;
  std::shared_ptr<spdlog::logger> log_;
  std::map<std::string, std::unique_ptr<nw::NavFile>, std::less<>> files_;
  std::unique_ptr<nw::OneRecordPerTime> single_;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "nav_writer";
  d.kind = imanav::PluginKind::Sink;
  d.version = "1.1.0";
  d.summary = "Writes navigation solutions: CSV per producer (round-trip doubles), KF-GINS navresult.nav or RTKLIB .pos";
  auto& s = d.params;
  s.text("format").def(std::string("csv")).oneOf({"csv", "kfgins_nav", "rtklib_pos"})
      .help("csv: <output_dir>/<producer>.csv per producer; kfgins_nav: KF-GINS navigation result; rtklib_pos: RTKLIB .pos (docs/data-formats.md)");
  s.text("file").def(std::string())
      .help("kfgins_nav / rtklib_pos: file, relative to the run's output directory (or absolute); default navresult.nav / navresult.pos");
  s.text("producer").def(std::string()).help("write only this producer's solutions; empty: all (kfgins_nav / rtklib_pos: exactly one producer)");
  s.integer("gps_week").def(std::int64_t{0}).in(0, 9999)
      .help("kfgins_nav / rtklib_pos: GPS week of t = 0 (0 with epoch_s 0: simulated runs, t written as seconds of week 0)");
  s.real("epoch_s").si("s").def(0.0).in(0, 604800)
      .help("kfgins_nav / rtklib_pos: GPS seconds of week of t = 0; for a KF-GINS replay csv_replay's epoch_s (one var for both)");
  s.text("pos_time_format").def(std::string("calendar")).oneOf({"calendar", "week"})
      .help("rtklib_pos: time as yyyy/mm/dd hh:mm:ss.sss (RTKLIB's default) or GPS week and seconds of week");
  s.integer("pos_time_decimals").def(std::int64_t{3}).in(0, 9).help("rtklib_pos: decimals of the seconds (RTKLIB timeu)");
  s.flag("pos_velocity").def(true).help("rtklib_pos: write the velocity columns vn ve vu sdvn ... sdvun (RTKLIB outvel)");
  s.integer("pos_quality").def(std::int64_t{5}).in(0, 6)
      .help("rtklib_pos: the Q of every record (1 fix, 2 float, 3 sbas, 4 dgps, 5 single, 6 ppp); solutions carry none");
  d.ports = {imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions of any number of producers")};
  d.create_node = [] { return std::make_unique<NavWriter>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

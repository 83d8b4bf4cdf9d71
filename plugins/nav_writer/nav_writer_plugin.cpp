// Sink plugin `nav_writer`: every navigation solution it receives, one CSV
// per producer, <output_dir>/<producer>.csv. Columns: docs/sources.md.
#include <charconv>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "imanav/io/fields.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

constexpr const char* kHeader =
    "t_s,lat_rad,lon_rad,h_m,vE,vN,vU,roll_rad,pitch_rad,yaw_rad,qw,qx,qy,qz,flags,imus_used\n";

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

class CsvFile {
 public:
  explicit CsvFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (!file_) throw std::runtime_error(path + ": error: cannot create file");
    line_.reserve(512);
    put(kHeader);
  }
  ~CsvFile() {
    if (file_) std::fclose(file_);
  }

  void write(const imanav::NavSolution& n) {
    line_.clear();
    imanav::io::appendSeconds(line_, n.header.t);
    const imanav::nav::EulerAngles e = imanav::nav::eulerFromQuat(n.q_nb);
    for (double v : {n.llh.x(), n.llh.y(), n.llh.z(), n.vel_enu.x(), n.vel_enu.y(), n.vel_enu.z(), e.roll, e.pitch,
                     e.yaw, n.q_nb.w(), n.q_nb.x(), n.q_nb.y(), n.q_nb.z()}) {
      number(v);
    }
    unsignedNumber(n.flags);
    unsignedNumber(n.imus_used);
    line_ += '\n';
    put(line_.c_str());
    ++rows_;
  }

  void close() {
    if (!file_) return;
    const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) throw std::runtime_error(path_ + ": error: write failed (disk full?)");
  }

  std::size_t rows() const { return rows_; }

 private:
  void put(const char* text) { std::fputs(text, file_); }
  void number(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    line_ += ',';
    line_.append(buf, r.ptr);
  }
  void unsignedNumber(std::uint32_t v) {
    char buf[16];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    line_ += ',';
    line_.append(buf, r.ptr);
  }

  std::string path_;
  std::FILE* file_;
  std::string line_;
  std::size_t rows_ = 0;
};

class NavWriter final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    dir_ = ctx.output_dir;
    log_ = ctx.log;
  }
  void start() override {
    if (dir_.empty()) log_->warn("no output directory (run with --out DIR): nothing is written");
  }
  void process(const imanav::Input& in, imanav::Output&) override {
    if (dir_.empty()) return;
    const auto& n = in.as<imanav::NavSolution>();
    auto it = files_.find(n.producer.view());
    if (it == files_.end()) {
      const std::string name(n.producer.view());
      it = files_.emplace(name, std::make_unique<CsvFile>(dir_ + "/" + fileNameOf(name))).first;
    }
    it->second->write(n);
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
  }

  std::string dir_;
  std::shared_ptr<spdlog::logger> log_;
  std::map<std::string, std::unique_ptr<CsvFile>, std::less<>> files_;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "nav_writer";
  d.kind = imanav::PluginKind::Sink;
  d.version = "1.0.0";
  d.summary = "Writes navigation solutions to <output_dir>/<producer>.csv (round-trip doubles)";
  d.ports = {imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions of any number of producers")};
  d.create_node = [] { return std::make_unique<NavWriter>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

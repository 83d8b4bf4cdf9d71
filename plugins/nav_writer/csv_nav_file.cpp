// nav_writer's csv format: one file per producer, columns in docs/sources.md.
#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "imanav/io/fields.hpp"
#include "imanav/nav/attitude.hpp"
#include "nav_file.hpp"

namespace imanav::nav_writer {

namespace {

constexpr const char* kHeader =
    "t_s,lat_rad,lon_rad,h_m,vE,vN,vU,roll_rad,pitch_rad,yaw_rad,qw,qx,qy,qz,flags,imus_used\n";

class CsvFile final : public NavFile {
 public:
  explicit CsvFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (!file_) throw std::runtime_error(path + ": error: cannot create file");
    line_.reserve(512);
    put(kHeader);
  }
  ~CsvFile() override {
    if (file_) std::fclose(file_);
  }

  void write(const NavSolution& n) override {
    line_.clear();
    io::appendSeconds(line_, n.header.t);
    const nav::EulerAngles e = nav::eulerFromQuat(n.q_nb);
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

  void close() override {
    if (!file_) return;
    const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) throw std::runtime_error(path_ + ": error: write failed (disk full?)");
  }

  std::size_t rows() const override { return rows_; }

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

}  // namespace

std::unique_ptr<NavFile> openCsvFile(const std::string& path) { return std::make_unique<CsvFile>(path); }

}  // namespace imanav::nav_writer

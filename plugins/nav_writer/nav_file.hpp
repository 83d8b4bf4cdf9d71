#pragma once
// The files nav_writer writes, one class per format behind one interface:
// csv (one file per producer, docs/sources.md), kfgins_nav
// (io::KfGinsNavWriter) and rtklib_pos (io::RtklibPosWriter). Writing a
// solution allocates nothing.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "imanav/io/rtklib.hpp"
#include "imanav/runtime/messages.hpp"

namespace imanav::nav_writer {

class NavFile {
 public:
  virtual ~NavFile() = default;
  virtual void write(const NavSolution& solution) = 0;
  // Writes what is held back and closes; throws when the file is incomplete.
  virtual void close() = 0;
  virtual std::size_t rows() const = 0;
};

// Today's CSV: "t_s,lat_rad,...,flags,imus_used", round-trip doubles.
std::unique_ptr<NavFile> openCsvFile(const std::string& path);

// A file of one producer in a format with one record per time: of several
// solutions with the same time (layer 2 emits a second one after a fix) the
// last is written; held back until a later time arrives or the file closes.
class OneRecordPerTime : public NavFile {
 public:
  void write(const NavSolution& solution) final;
  void close() final;
  std::size_t rows() const final { return rows_; }
  // Solutions replaced by a later one of the same time.
  std::size_t replaced() const { return replaced_; }

 protected:
  virtual void writeRecord(const NavSolution& solution) = 0;
  virtual void closeFile() = 0;

 private:
  std::optional<NavSolution> pending_;
  std::size_t rows_ = 0;
  std::size_t replaced_ = 0;
};

// epoch_gps: absolute GPS time (io/gps_time.hpp) of t = 0.
std::unique_ptr<OneRecordPerTime> openKfGinsFile(const std::string& path, Timestamp epoch_gps);

struct RtklibFileOptions {
  io::RtklibPosWriterOptions writer;
  int quality = 5;  // the Q of every record
};
std::unique_ptr<OneRecordPerTime> openRtklibFile(const std::string& path, const RtklibFileOptions& options);

}  // namespace imanav::nav_writer

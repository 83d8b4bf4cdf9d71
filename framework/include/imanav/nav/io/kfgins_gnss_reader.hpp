#pragma once
// Streams a KF-GINS GNSS text file, blank-separated:
//   7 columns:  time (s of week), lat (deg), lon (deg), h (m), std n e d (m)
//   13 columns: time, lat, lon, h, vel n e d (m/s), std n e d (m), vel std n e d (m/s)
// (docs/data-formats.md, "KF-GINS"). KF-GINS has no quality flag: all fixes are valid.
#include <filesystem>
#include <optional>

#include "imanav/nav/io/text_table.hpp"
#include "imanav/nav/io/validation.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav::io {

struct KfGinsGnssOptions {
  double epoch_s = 0.0;  // file time (s of week) that becomes t = 0
  ValidationOptions validation = ValidationOptions::forGnss();
};

class KfGinsGnssReader {
 public:
  explicit KfGinsGnssReader(const std::filesystem::path& file, KfGinsGnssOptions options = {});

  std::optional<GnssMeasurement> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  GnssMeasurement decode(const Row& row);

  KfGinsGnssOptions options_;
  Timestamp epoch_;
  TextTable table_;
};

}  // namespace imanav::nav::io

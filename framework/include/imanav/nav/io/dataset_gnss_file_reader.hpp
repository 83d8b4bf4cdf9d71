#pragma once
// Streams gnss.csv of an imanav dataset. A header-only file is valid (no GNSS).
#include <filesystem>
#include <optional>

#include "imanav/nav/io/text_table.hpp"
#include "imanav/nav/io/validation.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav::io {

class DatasetGnssFileReader {
 public:
  explicit DatasetGnssFileReader(const std::filesystem::path& file,
                                 ValidationOptions validation = ValidationOptions::forGnss());

  std::optional<GnssMeasurement> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  TextTable table_;
};

}  // namespace imanav::nav::io

#pragma once
// Streams truth.csv of an imanav dataset. A header-only file is valid (no truth).
#include <filesystem>
#include <optional>

#include "imanav/nav/io/text_table.hpp"
#include "imanav/nav/io/validation.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav::io {

class DatasetTruthFileReader {
 public:
  explicit DatasetTruthFileReader(const std::filesystem::path& file,
                                  ValidationOptions validation = ValidationOptions::forImu());

  std::optional<TruthSample> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  TextTable table_;
};

}  // namespace imanav::nav::io

#pragma once
// meta.yaml of an imanav dataset.
#include <filesystem>

#include "imanav/nav/io/dataset.hpp"

namespace imanav::nav::io {

// Doubles are written with full round-trip precision. Throws DataError when
// the file cannot be written.
void writeDatasetMeta(const std::filesystem::path& file, const DatasetMeta& meta);

// Throws DataError for a missing file and ConfigError (FILE:LINE:COLUMN) for
// bad YAML or bad values.
DatasetMeta readDatasetMeta(const std::filesystem::path& file);

}  // namespace imanav::nav::io

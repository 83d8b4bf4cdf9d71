#pragma once
// Writes an imanav dataset folder record by record (see docs/data-formats.md).
#include <filesystem>
#include <vector>

#include "imanav/nav/io/csv_record_writer.hpp"
#include "imanav/nav/io/dataset.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav::io {

class DatasetWriter {
 public:
  // Creates the folder if needed, writes meta.yaml and the header line of
  // imu_0.csv ... imu_{N-1}.csv, gnss.csv and truth.csv.
  DatasetWriter(const std::filesystem::path& folder, const DatasetMeta& meta);

  // Each file's records must come in strictly increasing time; NaN/inf values
  // are refused. Both give a DataError naming the file and line.
  void write(const ImuMeasurement& measurement);  // into imu_{imu_index}.csv
  void write(const GnssMeasurement& measurement);
  void write(const TruthSample& sample);

  // Flushes and closes every file; throws DataError if a write failed.
  void close();

 private:
  std::filesystem::path folder_;
  std::vector<CsvRecordWriter> imu_;
  CsvRecordWriter gnss_;
  CsvRecordWriter truth_;
};

// Writes a whole dataset at once.
void writeDataset(const std::filesystem::path& folder, const Dataset& dataset);

}  // namespace imanav::nav::io

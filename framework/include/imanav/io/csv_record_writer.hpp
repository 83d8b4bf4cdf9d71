#pragma once
// Writes one CSV file of time-stamped numeric records: the header line, then
// "t_s,value,...,flag,..." lines with nine-decimal seconds and round-trip
// doubles. Refuses NaN/inf values and non-increasing times (DataError naming
// the file and the line that would have been written).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "imanav/time.hpp"

namespace imanav::io {

class CsvRecordWriter {
 public:
  // Creates or truncates the file and writes the header (comma-separated column names).
  CsvRecordWriter(const std::filesystem::path& path, std::string header);

  // values and flags (written as 0/1) follow the time column in header order.
  void write(Timestamp t, std::span<const double> values, std::span<const bool> flags = {});
  // Flushes and closes; throws DataError when anything failed to reach the file.
  void close();

  std::size_t recordsWritten() const { return records_; }

 private:
  std::string file_name_;
  std::vector<std::string> column_names_;
  std::ofstream out_;
  std::string line_;
  std::size_t records_ = 0;
  Timestamp last_t_ = 0;
};

}  // namespace imanav::io

#pragma once
// A delimited numeric text file read row by row: optional header line,
// comments, a fixed column count, the bad-record policy and the time checks.
// Every format reader is built on it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imanav/nav/io/fields.hpp"
#include "imanav/nav/io/line_reader.hpp"
#include "imanav/nav/io/read_report.hpp"
#include "imanav/nav/io/row.hpp"
#include "imanav/nav/io/time_sequence_check.hpp"
#include "imanav/nav/io/validation.hpp"

namespace imanav::nav::io {

struct TableLayout {
  Delimiter delimiter = Delimiter::Comma;
  bool has_header = true;  // the first non-comment line holds the column names
  std::string comment_chars = "#";
  // Required fields per row; 0 takes the header's count, or without a header
  // the first data row's count.
  std::size_t column_count = 0;
  // False lets a file with a header but no data rows through (finish() does not throw).
  bool records_required = true;
};

class TextTable {
 public:
  // Opens the file and reads the header. Throws DataError for a missing or
  // empty file.
  TextTable(const std::filesystem::path& path, TableLayout layout, ValidationOptions validation);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t headerLineNumber() const { return header_line_; }
  const std::string& fileName() const { return lines_.fileName(); }
  const ValidationOptions& validation() const { return validation_; }
  Timestamp nominalInterval() const { return time_check_.nominalInterval(); }
  std::size_t columnCount() const { return layout_.column_count; }

  // Advances to the next data row with the right column count (rows with a
  // wrong count go through reject()). False at the end of the file.
  bool nextRow();
  // The current row; valid until the next call of nextRow().
  Row row() const { return Row(lines_, fields_, header_); }

  // Applies the bad-record policy to a problem found in the current row:
  // rethrows under Policy::Error, counts the row as skipped under Policy::Warn.
  void reject(const DataError& error);
  // Time order and gap checks for the current row, whose time t is in field time_field.
  Admission admit(Timestamp t, std::size_t time_field = 0);
  // Books count records of time t as handed out.
  void deliver(Timestamp t, std::size_t count = 1);
  // Call once nextRow() returned false. Throws DataError when no record was
  // delivered and the layout requires records.
  void finish();

  const ReadReport& report() const { return report_; }
  ReadReport& report() { return report_; }

 private:
  void readHeader();

  TableLayout layout_;
  ValidationOptions validation_;
  LineReader lines_;
  std::vector<std::string> header_;
  std::size_t header_line_ = 0;
  std::vector<std::string_view> fields_;
  TimeSequenceCheck time_check_;
  ReadReport report_;
  bool saw_any_line_ = false;
  bool finished_ = false;
};

}  // namespace imanav::nav::io

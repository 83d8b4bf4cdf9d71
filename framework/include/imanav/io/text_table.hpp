#pragma once
// Delimited numeric text files read row by row: the line reader, the parsed
// row with located errors, the time-sequence checks and the table every
// format reader is built on.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/validation.hpp"
#include "imanav/time.hpp"

namespace imanav::io {

// What a data reader can read: a regular file or a pipe (not a directory,
// a device or a socket).
bool isDataFileType(std::filesystem::file_type type);

// Reads a text file one line at a time, remembering where it is, so every
// error can name the file and the line. Blank lines are passed over; line
// ends may be \n or \r\n; a UTF-8 byte order mark at the start is dropped.
class LineReader {
 public:
  // comment_chars: a line whose first non-blank character is one of these is a
  // comment (still handed out by next(), see isComment()).
  // Throws DataError when the file is missing, a directory, a device or
  // socket, or unreadable, and (from next()) at a line longer than 1 MiB.
  explicit LineReader(const std::filesystem::path& path, std::string comment_chars = "#");

  // Advances to the next non-blank line; false at the end of the file.
  bool next();

  std::string_view text() const { return text_; }  // without the line break (and '\r')
  std::size_t number() const { return number_; }   // 1-based physical line number
  bool isComment() const;
  // False for a last line that stops without a line break: the file may be truncated.
  bool endedWithNewline() const { return ended_with_newline_; }
  std::size_t linesRead() const { return number_; }
  const std::string& fileName() const { return file_name_; }

 private:
  static constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;
  bool readLine();  // the next physical line into text_; false at the end
  std::string file_name_;
  std::string comment_chars_;
  std::ifstream in_;
  std::string text_;
  std::size_t number_ = 0;
  bool ended_with_newline_ = true;
};

// One data line split into fields, with accessors that parse a field or
// throw a DataError pointing at the file, line and column of that field.
class Row {
 public:
  // column_names may be empty (no header); all three must outlive the Row.
  Row(const LineReader& lines, const std::vector<std::string_view>& fields,
      const std::vector<std::string>& column_names);

  std::size_t size() const { return fields_->size(); }
  std::string_view field(std::size_t i) const;
  double number(std::size_t i) const;         // finite double
  // A finite double with |value| <= bound (physical_bounds.hpp), else a
  // fieldError naming what (e.g. "angular rate") and unit.
  double numberWithin(std::size_t i, double bound, const char* what, const char* unit) const;
  std::int64_t integer(std::size_t i) const;  // decimal integer
  bool flag(std::size_t i) const;             // 0 or 1
  Timestamp time(std::size_t i, std::int64_t nanos_per_unit) const;  // see parseDecimalNanos

  std::size_t lineNumber() const { return lines_->number(); }
  const std::string& fileName() const { return lines_->fileName(); }

  // An error about the whole line (column 0).
  DataError lineError(std::string message, std::string hint = {}) const;
  // An error about field i: the column is the field's character position,
  // and the message names the field by number and, when known, by header name.
  DataError fieldError(std::size_t i, std::string message, std::string hint = {}) const;

 private:
  std::string withTruncationHint(std::string hint) const;

  const LineReader* lines_;
  const std::vector<std::string_view>* fields_;
  const std::vector<std::string>* column_names_;
};

// Checks that record times increase strictly and flags gaps longer than
// ValidationOptions::max_gap_factor nominal intervals, applying the policies.
enum class Admission {
  Accepted,
  AcceptedAfterGap,  // a gap precedes this record (Policy::Warn), already counted
  Skipped,           // time did not increase (Policy::Warn), already counted
};

class TimeSequenceCheck {
 public:
  explicit TimeSequenceCheck(const ValidationOptions& options);

  // t is the record time of row, read from field time_field. Throws DataError
  // under Policy::Error; otherwise records the anomaly in report.
  Admission admit(Timestamp t, const Row& row, std::size_t time_field, ReadReport& report);

  // The configured nominal interval, else the first interval seen (0 before that).
  Timestamp nominalInterval() const { return nominal_interval_; }
  std::optional<Timestamp> previous() const { return previous_; }

 private:
  ValidationOptions options_;
  Timestamp nominal_interval_ = 0;
  std::optional<Timestamp> previous_;
};

// A delimited numeric text file read row by row: optional header line,
// comments, a fixed column count, the bad-record policy and the time checks.
// Every format reader is built on it.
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

// The read loop shared by the table-based readers: decode the next row, apply
// the bad-record policy to decoding errors, then the time checks.
// decode(const Row&) returns a record or throws DataError; time_of(record)
// gives its Timestamp. Returns std::nullopt at the end of the file (after
// TextTable::finish()).
template <class Decode, class TimeOf>
auto nextCheckedRecord(TextTable& table, Decode&& decode, TimeOf&& time_of, std::size_t time_field = 0)
    -> std::optional<std::invoke_result_t<Decode, const Row&>> {
  using Record = std::invoke_result_t<Decode, const Row&>;
  while (table.nextRow()) {
    const Row row = table.row();
    std::optional<Record> record;
    try {
      record = decode(row);
    } catch (const DataError& error) {
      table.reject(error);
      continue;
    }
    const Timestamp t = time_of(*record);
    if (table.admit(t, time_field) == Admission::Skipped) continue;
    table.deliver(t);
    return record;
  }
  table.finish();
  return std::nullopt;
}

// Drains any next()-style reader into a vector.
template <class Reader>
auto readAll(Reader& reader) {
  using Record = typename decltype(reader.next())::value_type;
  std::vector<Record> records;
  while (auto record = reader.next()) records.push_back(std::move(*record));
  return records;
}

}  // namespace imanav::io

#include "imanav/io/text_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"

namespace imanav::io {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

bool isBlank(std::string_view text) {
  return text.find_first_not_of(" \t") == std::string_view::npos;
}

}  // namespace

bool isDataFileType(std::filesystem::file_type type) {
  return type == std::filesystem::file_type::regular || type == std::filesystem::file_type::fifo;
}

LineReader::LineReader(const std::filesystem::path& path, std::string comment_chars)
    : file_name_(path.string()), comment_chars_(std::move(comment_chars)) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    throw DataError(file_name_, 0, 0, "file not found",
                    "check the path; a relative path is resolved from the working directory " +
                        std::filesystem::current_path(ec).string());
  }
  if (std::filesystem::is_directory(status)) {
    throw DataError(file_name_, 0, 0, "is a directory, expected a data file");
  }
  if (!isDataFileType(status.type())) {
    throw DataError(file_name_, 0, 0, "is a device or socket, expected a data file (a regular file or a pipe)");
  }
  in_.open(path, std::ios::in | std::ios::binary);
  if (!in_) {
    throw DataError(file_name_, 0, 0, std::string("cannot open file: ") + std::strerror(errno),
                    "check the file permissions");
  }
}

bool LineReader::readLine() {
  // std::getline without its unbounded growth: a file of one endless line
  // (a pipe of zeros, a binary file) is refused at kMaxLineBytes.
  text_.clear();
  std::streambuf& buffer = *in_.rdbuf();
  try {
    for (;;) {
      const int c = buffer.sbumpc();
      if (c == std::char_traits<char>::eof()) {
        ended_with_newline_ = false;
        return !text_.empty();
      }
      if (c == '\n') {
        ended_with_newline_ = true;
        return true;
      }
      if (text_.size() >= kMaxLineBytes) {
        throw DataError(file_name_, number_ + 1, 0, "line longer than 1 MiB",
                        "not a text data file (a binary file, or a file without line breaks)");
      }
      text_.push_back(static_cast<char>(c));
    }
  } catch (const std::ios_base::failure&) {
    throw DataError(file_name_, number_ + 1, 0, "read error", "the file or the disk may be damaged");
  }
}

bool LineReader::next() {
  while (readLine()) {
    ++number_;
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    if (number_ == 1 && text_.rfind(kUtf8ByteOrderMark, 0) == 0) text_.erase(0, kUtf8ByteOrderMark.size());
    if (!isBlank(text_)) return true;
  }
  return false;
}

bool LineReader::isComment() const {
  const auto first = text_.find_first_not_of(" \t");
  return first != std::string::npos && comment_chars_.find(text_[first]) != std::string::npos;
}

Row::Row(const LineReader& lines, const std::vector<std::string_view>& fields,
         const std::vector<std::string>& column_names)
    : lines_(&lines), fields_(&fields), column_names_(&column_names) {}

std::string_view Row::field(std::size_t i) const {
  if (i >= fields_->size()) {
    throw lineError("field " + std::to_string(i + 1) + " is missing (the line has " +
                    std::to_string(fields_->size()) + " fields)");
  }
  return (*fields_)[i];
}

double Row::number(std::size_t i) const {
  const Parsed<double> parsed = parseFiniteDouble(field(i));
  if (!parsed.value) throw fieldError(i, parsed.problem);
  return *parsed.value;
}

std::int64_t Row::integer(std::size_t i) const {
  const Parsed<std::int64_t> parsed = parseInteger(field(i));
  if (!parsed.value) throw fieldError(i, parsed.problem);
  return *parsed.value;
}

bool Row::flag(std::size_t i) const {
  const Parsed<std::int64_t> parsed = parseInteger(field(i));
  if (!parsed.value || (*parsed.value != 0 && *parsed.value != 1)) {
    throw fieldError(i, "'" + std::string(field(i)) + "' is not a flag", "write 0 or 1");
  }
  return *parsed.value == 1;
}

Timestamp Row::time(std::size_t i, std::int64_t nanos_per_unit) const {
  const Parsed<Timestamp> parsed = parseDecimalNanos(field(i), nanos_per_unit);
  if (!parsed.value) throw fieldError(i, parsed.problem);
  return *parsed.value;
}

DataError Row::lineError(std::string message, std::string hint) const {
  return DataError(lines_->fileName(), lines_->number(), 0, std::move(message),
                   withTruncationHint(std::move(hint)));
}

double Row::numberWithin(std::size_t i, double bound, const char* what, const char* unit) const {
  const double value = number(i);
  if (std::abs(value) > bound) {
    throw fieldError(i, std::string(what) + " " + describeDouble(value) + " " + unit + " is beyond any physical value (|" +
                            what + "| <= " + describeDouble(bound) + " " + unit + ")",
                     "a corrupt record, or a unit other than the one declared");
  }
  return value;
}

DataError Row::fieldError(std::size_t i, std::string message, std::string hint) const {
  std::string where = "field " + std::to_string(i + 1);
  if (i < column_names_->size()) where += " (" + (*column_names_)[i] + ")";
  std::size_t column = 0;
  if (i < fields_->size()) {
    column = static_cast<std::size_t>((*fields_)[i].data() - lines_->text().data()) + 1;
  }
  return DataError(lines_->fileName(), lines_->number(), column, where + ": " + message,
                   withTruncationHint(std::move(hint)));
}

std::string Row::withTruncationHint(std::string hint) const {
  if (lines_->endedWithNewline()) return hint;
  const std::string truncation = "the last line has no line break: the file may be truncated";
  return hint.empty() ? truncation : hint + "; " + truncation;
}

TimeSequenceCheck::TimeSequenceCheck(const ValidationOptions& options)
    : options_(options), nominal_interval_(options.nominal_interval_s > 0.0 ? fromSeconds(options.nominal_interval_s) : 0) {}

Admission TimeSequenceCheck::admit(Timestamp t, const Row& row, std::size_t time_field, ReadReport& report) {
  if (!previous_) {
    previous_ = t;
    return Admission::Accepted;
  }
  const Timestamp interval = t - *previous_;
  if (interval <= 0) {
    const std::string message =
        interval == 0 ? "duplicate timestamp " + formatSeconds(t) + " s (same as the previous record)"
                      : "time goes backwards: " + formatSeconds(t) + " s after " + formatSeconds(*previous_) + " s";
    const DataError error = row.fieldError(time_field, message,
                                           "records must be sorted by strictly increasing time; set "
                                           "on_bad_record to warn to skip such records");
    if (options_.on_bad_record == Policy::Error) throw error;
    report.countSkipped(error.what());
    return Admission::Skipped;
  }
  previous_ = t;
  if (nominal_interval_ == 0) {
    nominal_interval_ = interval;
    return Admission::Accepted;
  }
  if (options_.max_gap_factor <= 0.0 ||
      static_cast<double>(interval) <= options_.max_gap_factor * static_cast<double>(nominal_interval_)) {
    return Admission::Accepted;
  }
  const DataError error = row.fieldError(
      time_field,
      "time gap of " + formatSeconds(interval) + " s before this record (nominal interval " +
          formatSeconds(nominal_interval_) + " s, limit " + describeDouble(options_.max_gap_factor) + " intervals)",
      "set on_gap to warn to accept gaps, or raise max_gap_factor");
  if (options_.on_gap == Policy::Error) throw error;
  report.countGap(error.what());
  return Admission::AcceptedAfterGap;
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

}  // namespace

TextTable::TextTable(const std::filesystem::path& path, TableLayout layout, ValidationOptions validation)
    : layout_(std::move(layout)),
      validation_(validation),
      lines_(path, layout_.comment_chars),
      time_check_(validation) {
  if (layout_.has_header) readHeader();
}

void TextTable::readHeader() {
  while (lines_.next()) {
    saw_any_line_ = true;
    if (lines_.isComment()) continue;
    std::vector<std::string_view> names;
    splitFields(lines_.text(), layout_.delimiter, names);
    for (const auto name : names) header_.emplace_back(name);
    header_line_ = lines_.number();
    if (layout_.column_count == 0) layout_.column_count = header_.size();
    report_.lines_read = lines_.linesRead();
    return;
  }
  report_.lines_read = lines_.linesRead();
  throw DataError(lines_.fileName(), 0, 0,
                  !saw_any_line_ ? "file is empty" : "no header line (the file holds only comments)",
                  "expected a header line with the column names");
}

bool TextTable::nextRow() {
  while (lines_.next()) {
    report_.lines_read = lines_.linesRead();
    saw_any_line_ = true;
    if (lines_.isComment()) continue;
    splitFields(lines_.text(), layout_.delimiter, fields_);
    if (layout_.column_count == 0) layout_.column_count = fields_.size();
    if (fields_.size() == layout_.column_count) return true;
    std::string hint;
    if (!header_.empty()) {
      hint = "the header on line " + std::to_string(header_line_) + " names " + std::to_string(header_.size()) +
             " columns: " + joined(header_);
    } else {
      hint = "every row must have as many fields as the first data row";
    }
    reject(row().lineError("expected " + std::to_string(layout_.column_count) + " fields, found " +
                               std::to_string(fields_.size()),
                           hint));
  }
  report_.lines_read = lines_.linesRead();
  return false;
}

void TextTable::reject(const DataError& error) {
  if (validation_.on_bad_record == Policy::Error) throw error;
  report_.countSkipped(error.what());
}

Admission TextTable::admit(Timestamp t, std::size_t time_field) {
  return time_check_.admit(t, row(), time_field, report_);
}

void TextTable::deliver(Timestamp t, std::size_t count) { report_.countRecords(t, count); }

void TextTable::finish() {
  if (finished_) return;
  finished_ = true;
  if (!layout_.records_required || report_.records > 0) return;
  if (report_.skipped > 0) {
    throw DataError(lines_.fileName(), 0, 0,
                    "no usable records: all " + std::to_string(report_.skipped) + " records were skipped",
                    "see ReadReport::warnings for the reasons");
  }
  if (!saw_any_line_) throw DataError(lines_.fileName(), 0, 0, "file is empty");
  throw DataError(lines_.fileName(), 0, 0, "no data records",
                  layout_.has_header ? "the file holds only the header line" : "the file holds only comments");
}

}  // namespace imanav::io

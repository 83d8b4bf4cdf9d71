#include "imanav/nav/io/text_table.hpp"

#include <utility>

#include "imanav/nav/io/data_error.hpp"

namespace imanav::nav::io {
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

}  // namespace imanav::nav::io

#include "imanav/io/csv_record_writer.hpp"

#include <cmath>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"

namespace imanav::io {

CsvRecordWriter::CsvRecordWriter(const std::filesystem::path& path, std::string header)
    : file_name_(path.string()), out_(path, std::ios::out | std::ios::trunc | std::ios::binary) {
  std::vector<std::string_view> names;
  splitFields(header, Delimiter::Comma, names);
  for (const auto name : names) column_names_.emplace_back(name);
  if (!out_) throw DataError(file_name_, 0, 0, "cannot create file", "check the folder exists and is writable");
  out_ << header << '\n';
}

void CsvRecordWriter::write(Timestamp t, std::span<const double> values, std::span<const bool> flags) {
  const std::size_t line = records_ + 2;
  if (values.size() + flags.size() + 1 != column_names_.size()) {
    throw DataError(file_name_, line, 0,
                    "internal: record has " + std::to_string(values.size() + flags.size() + 1) +
                        " fields, header has " + std::to_string(column_names_.size()));
  }
  if (records_ > 0 && t <= last_t_) {
    throw DataError(file_name_, line, 0,
                    "refusing to write time " + formatSeconds(t) + " s after " + formatSeconds(last_t_) + " s",
                    "records of one file must have strictly increasing times");
  }
  line_.clear();
  appendSeconds(line_, t);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw DataError(file_name_, line, 0, "refusing to write a NaN or infinite value in column " + column_names_[i + 1],
                      "the data source produced a non-finite number");
    }
    line_ += ',';
    appendDouble(line_, values[i]);
  }
  for (const bool flag : flags) line_.append(flag ? ",1" : ",0");
  line_ += '\n';
  out_ << line_;
  last_t_ = t;
  ++records_;
}

void CsvRecordWriter::close() {
  if (!out_.is_open()) return;
  out_.close();
  if (!out_) throw DataError(file_name_, 0, 0, "write failed", "the disk may be full");
}

}  // namespace imanav::io

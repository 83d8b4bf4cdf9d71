#pragma once
// One data line split into fields, with accessors that parse a field or
// throw a DataError pointing at the file, line and column of that field.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "imanav/nav/io/data_error.hpp"
#include "imanav/nav/io/line_reader.hpp"
#include "imanav/time.hpp"

namespace imanav::nav::io {

class Row {
 public:
  // column_names may be empty (no header); all three must outlive the Row.
  Row(const LineReader& lines, const std::vector<std::string_view>& fields,
      const std::vector<std::string>& column_names);

  std::size_t size() const { return fields_->size(); }
  std::string_view field(std::size_t i) const;
  double number(std::size_t i) const;         // finite double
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

}  // namespace imanav::nav::io

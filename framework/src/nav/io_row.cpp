#include "imanav/nav/io/row.hpp"

#include <utility>

#include "imanav/nav/io/fields.hpp"

namespace imanav::nav::io {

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

}  // namespace imanav::nav::io

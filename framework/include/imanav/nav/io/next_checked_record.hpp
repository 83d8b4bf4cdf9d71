#pragma once
// The read loop shared by the table-based readers: decode the next row, apply
// the bad-record policy to decoding errors, then the time checks.
#include <cstddef>
#include <optional>
#include <type_traits>

#include "imanav/nav/io/text_table.hpp"

namespace imanav::nav::io {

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

}  // namespace imanav::nav::io

#pragma once
// Drains any next()-style reader into a vector.
#include <utility>
#include <vector>

namespace imanav::nav::io {

template <class Reader>
auto readAll(Reader& reader) {
  using Record = typename decltype(reader.next())::value_type;
  std::vector<Record> records;
  while (auto record = reader.next()) records.push_back(std::move(*record));
  return records;
}

}  // namespace imanav::nav::io

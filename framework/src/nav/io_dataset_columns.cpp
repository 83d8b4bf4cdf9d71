#include "imanav/nav/io/dataset_columns.hpp"

#include <string>

#include "imanav/nav/io/data_error.hpp"

namespace imanav::nav::io {

void requireDatasetHeader(const TextTable& table, std::string_view expected, std::string_view file_kind) {
  std::string found;
  for (const auto& name : table.header()) found.append(found.empty() ? "" : ",").append(name);
  if (found == expected) return;
  throw DataError(table.fileName(), table.headerLineNumber(), 0,
                  "header does not match the imanav dataset " + std::string(file_kind) + " format: '" + found + "'",
                  "expected exactly: " + std::string(expected));
}

}  // namespace imanav::nav::io

#pragma once
// A whole small file (a run summary, a latency report) replaced in one step:
// written beside its final name and renamed over it, so that a reader in
// another process (imanav launch's parts share one output folder) sees the
// old file or the new one, never half of it.
#include <filesystem>
#include <string_view>

namespace imanav {

// Throws std::runtime_error naming the file when it cannot be written.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace imanav

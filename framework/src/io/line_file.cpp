#include "line_file.hpp"

#include <algorithm>

#include "imanav/io/data_error.hpp"

namespace imanav::io {

LineFile::LineFile(const std::filesystem::path& path) : file_name_(path.string()), file_(std::fopen(file_name_.c_str(), "wb")) {
  if (!file_) throw DataError(file_name_, 0, 0, "cannot create file", "check the folder exists and is writable");
}

LineFile::~LineFile() {
  if (file_) std::fclose(file_);
}

void LineFile::put(std::string_view text) {
  if (!file_) throw DataError(file_name_, lines_ + 1, 0, "internal: writing after close()");
  std::fwrite(text.data(), 1, text.size(), file_);
  lines_ += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

void LineFile::close() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw DataError(file_name_, 0, 0, "write failed", "the disk may be full");
}

}  // namespace imanav::io

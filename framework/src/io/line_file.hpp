#pragma once
// The text file the line-oriented writers of the io library (KF-GINS
// navresult, RTKLIB .pos) write through, and their printf-style formatting: created or truncated on opening,
// lines appended to the stdio buffer without allocating, everything flushed
// on close() (a DataError when anything failed to reach the file) or, after
// an error, by the destructor.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace imanav::io {

// Appends printf-formatted text to line: through a stack buffer, so without
// allocating unless line's capacity is exceeded (an absurdly large number).
template <class... Args>
void appendPrintf(std::string& line, const char* format, Args... args) {
  char buffer[256];
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  if (n < 0) return;
  const auto length = static_cast<std::size_t>(n);
  if (length < sizeof buffer) {
    line.append(buffer, length);
    return;
  }
  const std::size_t start = line.size();
  line.resize(start + length + 1);
  std::snprintf(line.data() + start, length + 1, format, args...);
  line.resize(start + length);
}

class LineFile {
 public:
  explicit LineFile(const std::filesystem::path& path);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  // Appends text (one or more complete lines, each ending in '\n').
  void put(std::string_view text);
  void close();

  const std::string& fileName() const { return file_name_; }
  // Lines put so far (the next line's number is linesWritten() + 1).
  std::size_t linesWritten() const { return lines_; }

 private:
  std::string file_name_;
  std::FILE* file_ = nullptr;
  std::size_t lines_ = 0;
};

}  // namespace imanav::io

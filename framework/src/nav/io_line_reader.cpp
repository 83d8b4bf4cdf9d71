#include "imanav/nav/io/line_reader.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "imanav/nav/io/data_error.hpp"

namespace imanav::nav::io {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

bool isBlank(std::string_view text) {
  return text.find_first_not_of(" \t") == std::string_view::npos;
}

}  // namespace

LineReader::LineReader(const std::filesystem::path& path, std::string comment_chars)
    : file_name_(path.string()), comment_chars_(std::move(comment_chars)) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    throw DataError(file_name_, 0, 0, "file not found",
                    "check the path; a relative path is resolved from the working directory " +
                        std::filesystem::current_path(ec).string());
  }
  if (std::filesystem::is_directory(status)) {
    throw DataError(file_name_, 0, 0, "is a directory, expected a data file");
  }
  in_.open(path, std::ios::in | std::ios::binary);
  if (!in_) {
    throw DataError(file_name_, 0, 0, std::string("cannot open file: ") + std::strerror(errno),
                    "check the file permissions");
  }
}

bool LineReader::next() {
  while (std::getline(in_, text_)) {
    ++number_;
    ended_with_newline_ = !in_.eof();
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    if (number_ == 1 && text_.rfind(kUtf8ByteOrderMark, 0) == 0) text_.erase(0, kUtf8ByteOrderMark.size());
    if (!isBlank(text_)) return true;
  }
  if (in_.bad()) {
    throw DataError(file_name_, number_ + 1, 0, "read error", "the file or the disk may be damaged");
  }
  return false;
}

bool LineReader::isComment() const {
  const auto first = text_.find_first_not_of(" \t");
  return first != std::string::npos && comment_chars_.find(text_[first]) != std::string::npos;
}

}  // namespace imanav::nav::io

#pragma once
// Reads a text file one line at a time, remembering where it is, so every
// error can name the file and the line. Blank lines are passed over; line
// ends may be \n or \r\n; a UTF-8 byte order mark at the start is dropped.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace imanav::nav::io {

class LineReader {
 public:
  // comment_chars: a line whose first non-blank character is one of these is a
  // comment (still handed out by next(), see isComment()).
  // Throws DataError when the file is missing, a directory, or unreadable.
  explicit LineReader(const std::filesystem::path& path, std::string comment_chars = "#");

  // Advances to the next non-blank line; false at the end of the file.
  bool next();

  std::string_view text() const { return text_; }  // without the line break (and '\r')
  std::size_t number() const { return number_; }   // 1-based physical line number
  bool isComment() const;
  // False for a last line that stops without a line break: the file may be truncated.
  bool endedWithNewline() const { return ended_with_newline_; }
  std::size_t linesRead() const { return number_; }
  const std::string& fileName() const { return file_name_; }

 private:
  std::string file_name_;
  std::string comment_chars_;
  std::ifstream in_;
  std::string text_;
  std::size_t number_ = 0;
  bool ended_with_newline_ = true;
};

}  // namespace imanav::nav::io

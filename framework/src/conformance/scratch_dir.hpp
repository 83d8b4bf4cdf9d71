#pragma once
// A temporary output directory for the nodes under test: both runs of a
// plugin write to the same path (so a file that records its own location
// still compares equal), emptied between runs, removed at the end.
#include <map>
#include <string>

namespace imanav::conformance::detail {

class ScratchDir {
 public:
  ScratchDir();  // path() is empty if no directory could be made
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::string& path() const { return path_; }
  // Every regular file below path(): relative path -> bytes; then empties path().
  std::map<std::string, std::string> takeFiles();

 private:
  std::string path_;
};

}  // namespace imanav::conformance::detail

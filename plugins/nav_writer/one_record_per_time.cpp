#include "nav_file.hpp"

namespace imanav::nav_writer {

void OneRecordPerTime::write(const NavSolution& solution) {
  if (pending_ && pending_->header.t == solution.header.t) {
    *pending_ = solution;
    ++replaced_;
    return;
  }
  if (pending_) {
    writeRecord(*pending_);
    ++rows_;
  }
  pending_ = solution;
}

void OneRecordPerTime::close() {
  if (pending_) {
    const NavSolution last = *pending_;
    pending_.reset();
    writeRecord(last);
    ++rows_;
  }
  closeFile();
}

}  // namespace imanav::nav_writer

#include "imanav/io/imu_stream.hpp"

#include <utility>

namespace imanav::io {

ImuStreamMerger::ImuStreamMerger(std::vector<std::unique_ptr<ImuSource>> sources)
    : sources_(std::move(sources)), pending_(sources_.size()) {}

std::optional<nav::ImuMeasurement> ImuStreamMerger::next() {
  if (!primed_) {
    for (std::size_t i = 0; i < sources_.size(); ++i) pending_[i] = sources_[i]->next();
    primed_ = true;
  }
  std::optional<std::size_t> earliest;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    if (!pending_[i]) continue;
    if (!earliest) {
      earliest = i;
      continue;
    }
    const nav::ImuMeasurement& best = *pending_[*earliest];
    const nav::ImuMeasurement& candidate = *pending_[i];
    if (candidate.t < best.t || (candidate.t == best.t && candidate.imu_index < best.imu_index)) earliest = i;
  }
  if (!earliest) return std::nullopt;
  std::optional<nav::ImuMeasurement> result = std::move(pending_[*earliest]);
  pending_[*earliest] = sources_[*earliest]->next();
  return result;
}

}  // namespace imanav::io

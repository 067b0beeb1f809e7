#include "core/mcl/scan_history.hpp"

#include <algorithm>

namespace lineloc {

void ScanHistory::advance(const Pose2& odometry_delta) {
  // New frame = old frame composed with the delta, so a pose P in the old frame is delta^-1 * P in the new.
  const Pose2 back = odometry_delta.inverse();
  const double metres = odometry_delta.translation().norm();
  for (Entry& e : entries_) {
    e.frame = back.compose(e.frame);
    e.travelled += metres;
  }
}

void ScanHistory::add(const ScanSamples& samples) {
  entries_.push_back(Entry{samples, Pose2{}, 0.0});
  while (static_cast<int>(entries_.size()) > capacity_) entries_.pop_front();
}

void ScanHistory::keep_newest(int count) {
  while (static_cast<int>(entries_.size()) > std::max(count, 0)) entries_.pop_front();
}

}  // namespace lineloc

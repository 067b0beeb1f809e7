// The last few scans, each kept in its own robot frame with where that frame lies in the current one (the
// odometry since). Recovery stitches them into one cloud: a single scan that sees one or two walls fits
// hundreds of places on a campus map, a stretch of route placed by the odometry fits few.
#pragma once

#include <deque>

#include "core/geometry/types.hpp"
#include "core/likelihood/scan_samples.hpp"

namespace lineloc {

class ScanHistory {
 public:
  struct Entry {
    ScanSamples samples;   // in the robot frame of that scan
    Pose2 frame;           // that robot frame in the current one
    double travelled = 0;  // metres driven since that scan (the odometry's error grows with it)
  };

  explicit ScanHistory(int capacity = 1) : capacity_(capacity < 1 ? 1 : capacity) {}

  // The robot moved by `odometry_delta` (in its previous frame): every kept frame is re-expressed.
  void advance(const Pose2& odometry_delta);
  // The scan just taken, at the identity of the current frame; the oldest goes beyond capacity.
  void add(const ScanSamples& samples);
  // Forgets all but the newest `count` scans (a kidnap: scans before it are not where the odometry says).
  void keep_newest(int count);
  void clear() { entries_.clear(); }

  int size() const { return static_cast<int>(entries_.size()); }
  const std::deque<Entry>& entries() const { return entries_; }

 private:
  int capacity_;
  std::deque<Entry> entries_;
};

}  // namespace lineloc

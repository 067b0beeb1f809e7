// `linelocd --record DIR`: writes what the daemon sees as a session v1 (DESIGN.md §5) that `lineloc replay`
// reproduces: session.yaml (the start the daemon used), map.yaml (a copy of its map), camera.yaml, raw frames
// with their measured pan/tilt angles (frames/, frames.txt), the OmniScans (scans/*.ply, scans.txt) and the
// wheel odometry (odometry.tum). Times are unix seconds; the frames carry the scan index they built.
//
// Thread context: open() and finish() on the main thread; record_scan() on the acquisition thread only;
// record_odometry() on the pose thread only. The two halves share nothing until finish().
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/scan/omni_scan.hpp"
#include "core/session/session.hpp"
#include "daemon/pipeline/daemon_clock.hpp"
#include "drivers/xb3/frame_pool.hpp"
#include "drivers/xb3/frame_recorder.hpp"

namespace lineloc::daemon {

struct RecordedView {
  const drivers::RawFrame* frame = nullptr;
  double pan_deg = 0, tilt_deg = 0;
};

class SessionRecorder {
 public:
  // Creates DIR (it must be empty or absent, so no earlier recording is mixed in), copies camera.yaml when
  // given, and writes session.yaml now so that a crash still leaves a loadable session.
  static Result<std::unique_ptr<SessionRecorder>> open(const std::filesystem::path& dir,
                                                       const std::filesystem::path& map,
                                                       const std::filesystem::path& camera_yaml,
                                                       const std::optional<InitialPose>& start);

  // Acquisition thread: one scan's views (may be empty: replay of point scans) and the OmniScan built from
  // them, at unix time t. Writes files at once (the robot stands while scanning, and this is off the driver
  // threads).
  Status record_scan(double t, std::span<const RecordedView> views, const OmniScan& scan);
  // Pose thread: the odometry pose (odom frame) at unix time t. Buffered; written by flush_odometry() and
  // finish().
  void record_odometry(double t, const Pose2& odom);
  Status flush_odometry();
  // Main thread, after the threads stopped: writes scans.txt, frames.txt and odometry.tum in full.
  Status finish();

  const std::filesystem::path& dir() const { return dir_; }
  std::size_t scans() const { return scans_.size(); }

 private:
  // Frames carry CLOCK_MONOTONIC stamps; frames.txt is on the session's clock (unix seconds), like
  // scans.txt and odometry.tum.
  explicit SessionRecorder(std::filesystem::path dir) : dir_(dir), frames_(std::move(dir), unix_at(0)) {}

  std::filesystem::path dir_;
  drivers::FrameRecorder frames_;
  std::vector<ScanEntry> scans_;
  std::vector<StampedPose> odometry_;
};

}  // namespace lineloc::daemon

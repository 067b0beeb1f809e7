#include "daemon/record/session_recorder.hpp"

#include <cstdio>
#include <system_error>

namespace lineloc::daemon {

namespace fs = std::filesystem;

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::open(const fs::path& dir, const fs::path& map,
                                                               const fs::path& camera_yaml,
                                                               const std::optional<InitialPose>& start) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    return Error{"--record " + dir.string() + ": the folder is not empty (record into a new folder)"};
  }
  fs::create_directories(dir / "scans", ec);
  if (ec) return Error{"--record " + dir.string() + ": cannot create it: " + ec.message()};
  std::unique_ptr<SessionRecorder> r(new SessionRecorder(dir));
  if (!camera_yaml.empty()) {
    fs::copy_file(camera_yaml, dir / "camera.yaml", fs::copy_options::overwrite_existing, ec);
    if (ec) return Error{"--record: cannot copy " + camera_yaml.string() + ": " + ec.message()};
  }
  // The map goes into the session too, so the recording replays wherever it is copied.
  fs::copy_file(map, dir / "map.yaml", fs::copy_options::overwrite_existing, ec);
  if (ec) return Error{"--record: cannot copy the map " + map.string() + ": " + ec.message()};
  if (Status s = write_session_yaml(dir, "map.yaml", start); !s.ok()) return s.error();
  if (Status s = r->finish(); !s.ok()) return s.error();  // empty scans.txt and odometry.tum: loadable now
  return r;
}

Status SessionRecorder::record_scan(double t, std::span<const RecordedView> views, const OmniScan& scan) {
  const int index = static_cast<int>(scans_.size());
  char name[32];
  std::snprintf(name, sizeof name, "scans/%06d.ply", index);
  if (Status s = write_ply(dir_ / name, scan, PlyEncoding::kBinaryLittleEndian, true); !s.ok()) return s;
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (views[v].frame == nullptr) continue;
    if (Status s =
            frames_.record(*views[v].frame, index, static_cast<int>(v), views[v].pan_deg, views[v].tilt_deg);
        !s.ok()) {
      return s;
    }
  }
  scans_.push_back(ScanEntry{t, fs::path(name)});  // relative: the session stays loadable when moved
  return ok_status();
}

void SessionRecorder::record_odometry(double t, const Pose2& odom) { odometry_.push_back({t, odom}); }

Status SessionRecorder::flush_odometry() { return write_tum(dir_ / "odometry.tum", odometry_); }

Status SessionRecorder::finish() {
  if (Status s = write_scans_txt(dir_, scans_); !s.ok()) return s;
  if (frames_.frames() > 0) {
    if (Status s = frames_.finish(); !s.ok()) return s;
  }
  return flush_odometry();
}

}  // namespace lineloc::daemon

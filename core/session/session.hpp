// Session v1 (DESIGN.md §5): a recorded or simulated run on disk, TUM RGB-D style.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/scan/omni_scan.hpp"

namespace lineloc {

struct StampedPose {
  double t = 0;
  Pose2 pose;
};

// session.yaml `initial_pose: {x, y, sigma_xy, theta?, sigma_theta?}`: metres, and theta / sigma_theta in
// RADIANS in the file as well as in memory (not degrees). sigma_theta requires theta.
struct InitialPose {
  double x = 0;
  double y = 0;
  double sigma_xy = 0;
  std::optional<double> theta;        // radians in memory; absent = orientation unknown
  std::optional<double> sigma_theta;  // radians
};

struct ScanEntry {
  double t = 0;
  std::optional<std::filesystem::path> ply;  // absolute; absent = build from frames
};

struct FrameEntry {
  double t = 0;
  int scan = 0;
  int view = 0;
  double pan_deg = 0;
  double tilt_deg = 0;
  std::filesystem::path image;  // absolute
};

struct Session {
  std::filesystem::path dir;
  std::filesystem::path map_path;           // absolute (resolved against dir)
  std::optional<InitialPose> initial_pose;  // absent = global localization over the map's extent
  std::vector<StampedPose> odometry;
  std::vector<ScanEntry> scans;
  std::optional<std::vector<StampedPose>> groundtruth;
  std::vector<FrameEntry> frames;
  std::optional<std::filesystem::path> camera_yaml;
};

// TUM trajectory files: "t x y z qx qy qz qw" per line, '#' comments; z and roll/pitch are ignored.
Result<std::vector<StampedPose>> read_tum(const std::filesystem::path& path);
Status write_tum(const std::filesystem::path& path, const std::vector<StampedPose>& poses);

// Linear interpolation of x, y and (shortest-arc) theta at time t; Error when t is outside the trajectory.
Result<Pose2> interpolate_pose(const std::vector<StampedPose>& poses, double t);

// PLY 1.0 (ascii or binary_little_endian), element vertex with float x, y, z and optional float building.
enum class PlyEncoding { kAscii, kBinaryLittleEndian };
Result<OmniScan> read_ply(const std::filesystem::path& path);
Status write_ply(const std::filesystem::path& path, const OmniScan& scan, PlyEncoding encoding,
                 bool with_building);

// Loads session.yaml, odometry.tum, scans.txt and the optional groundtruth.tum, frames.txt, camera.yaml.
// Every error names the file, the line and the reason. Scans are not loaded (read_ply per entry).
Result<Session> load_session(const std::filesystem::path& dir);

// Writes session.yaml (map path stored relative to the session folder when possible).
Status write_session_yaml(const std::filesystem::path& dir, const std::filesystem::path& map_relative,
                          const std::optional<InitialPose>& initial_pose);
// Writes scans.txt: "t relative/path.ply" per line.
Status write_scans_txt(const std::filesystem::path& dir, const std::vector<ScanEntry>& scans);

}  // namespace lineloc

#include "sim/session/session_output.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <random>
#include <string>

#include "core/map/map_yaml.hpp"
#include "core/session/session.hpp"
#include "sim/session/frame_output.hpp"

namespace lineloc::sim {
namespace fs = std::filesystem;
namespace {

Status write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) return Error{path.string() + ": cannot create file"};
  out << text;
  out.flush();
  if (!out) return Error{path.string() + ": write failed (disk full?)"};
  return ok_status();
}

void emit_pose(YAML::Emitter& e, const Pose2& p) {
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << p.x << YAML::Key << "y"
    << YAML::Value << p.y << YAML::Key << "theta" << YAML::Value << p.theta << YAML::EndMap;
}

std::string truth_yaml(const SimulatedSession& s, const WrittenSession& written) {
  const SimOptions& o = s.options;
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::Comment(
      "Ground truth of a simulated session: for evaluation only, never read by the localizer.");
  e << YAML::BeginMap;
  e << YAML::Key << "lineloc_sim_truth" << YAML::Value << 1;
  e << YAML::Key << "seed" << YAML::Value << o.seed;
  e << YAML::Key << "scans" << YAML::Value << s.run.scans.size();
  e << YAML::Key << "route_length" << YAML::Value << s.run.route_length;
  e << YAML::Key << "start" << YAML::Value;
  emit_pose(e, s.run.start);
  if (s.run.kidnap) {
    const Kidnap& k = *s.run.kidnap;
    e << YAML::Key << "kidnap" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "before_scan" << YAML::Value << k.before_scan << YAML::Key << "t" << YAML::Value << k.t;
    e << YAML::Key << "from" << YAML::Value;
    emit_pose(e, k.from);
    e << YAML::Key << "to" << YAML::Value;
    emit_pose(e, k.to);
    e << YAML::EndMap;
  }
  const OdometryErrors& oe = s.run.odometry_errors;
  e << YAML::Key << "odometry" << YAML::Value << YAML::BeginMap << YAML::Key << "left_scale" << YAML::Value
    << oe.left_scale << YAML::Key << "right_scale" << YAML::Value << oe.right_scale << YAML::Key
    << "track_width" << YAML::Value << o.drive.odometry.track_width << YAML::Key << "assumed_track_width"
    << YAML::Value << oe.assumed_track_width << YAML::EndMap;
  int missing_polygons = 0, missing_segments = 0, badly_drawn = 0;
  for (const FeatureError& f : s.map_errors.polygons) {
    missing_polygons += f.missing;
    badly_drawn += f.badly_drawn && !f.missing;
  }
  for (const FeatureError& f : s.map_errors.segments) missing_segments += f.missing;
  e << YAML::Key << "map_errors" << YAML::Value << YAML::BeginMap << YAML::Key << "drawing_sigma"
    << YAML::Value << o.map_errors.drawing_sigma << YAML::Key << "drawing_rotation_deg" << YAML::Value
    << o.map_errors.drawing_rotation_deg << YAML::Key << "badly_drawn_fraction" << YAML::Value
    << o.map_errors.badly_drawn_fraction << YAML::Key << "badly_drawn_polygons" << YAML::Value << badly_drawn
    << YAML::Key << "max_shift" << YAML::Value << o.map_errors.max_shift << YAML::Key << "max_rotation_deg"
    << YAML::Value << o.map_errors.max_rotation_deg << YAML::Key << "missing_polygons" << YAML::Value
    << missing_polygons << YAML::Key << "missing_segments" << YAML::Value << missing_segments << YAML::EndMap;
  e << YAML::Key << "world" << YAML::Value << YAML::BeginMap << YAML::Key << "buildings" << YAML::Value
    << s.world.buildings.size() << YAML::Key << "free_walls" << YAML::Value << s.world.free_walls.size()
    << YAML::Key << "trees" << YAML::Value << s.world.trees.size() << YAML::EndMap;
  e << YAML::Key << "stereo" << YAML::Value << YAML::BeginMap << YAML::Key << "sigma_d" << YAML::Value
    << o.scan.stereo.sigma_d << YAML::Key << "max_depth" << YAML::Value << o.scan.stereo.max_depth
    << YAML::Key << "rays" << YAML::Value << o.scan.rays << YAML::EndMap;
  // Whether the PLYs carry the building field is not recorded here: --no-classifier must change nothing
  // but that field.
  e << YAML::Key << "classifier" << YAML::Value << YAML::BeginMap << YAML::Key << "tree_error" << YAML::Value
    << o.classifier.tree_error << YAML::Key << "building_miss_rate" << YAML::Value
    << o.classifier.building_miss_rate << YAML::EndMap;
  e << YAML::Key << "points_per_scan" << YAML::Value << YAML::Flow << written.points_per_scan;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string trees_txt(const World& world) {
  std::string text =
      "# true trees: x y trunk_radius trunk_height crown_radius crown_half_height crown_centre_z (metres)\n";
  char line[256];
  for (const Tree& t : world.trees) {
    std::snprintf(line, sizeof(line), "%.3f %.3f %.3f %.3f %.3f %.3f %.3f\n", t.position.x(), t.position.y(),
                  t.trunk_radius, t.trunk_height, t.crown_radius, t.crown_half_height, t.crown_centre_z);
    text += line;
  }
  return text;
}

// A name beside `out` that no other writer uses: the target's name plus a random suffix.
fs::path temporary_sibling(const fs::path& out) {
  std::random_device rd;
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  for (int i = 0; i < 100; ++i) {
    const fs::path candidate = parent / ("." + out.filename().string() + ".tmp-" + std::to_string(rd()));
    if (!fs::exists(candidate)) return candidate;
  }
  return parent / ("." + out.filename().string() + ".tmp");
}

}  // namespace

Result<WrittenSession> write_session_files(const SimulatedSession& s, const fs::path& dir,
                                           const ScanProgress& progress) {
  std::error_code ec;
  fs::create_directories(dir / "scans", ec);
  if (ec) return Error{(dir / "scans").string() + ": cannot create folder: " + ec.message()};
  if (Status st = save_map(dir / "map.yaml", s.localizer_map); !st) return st.error();
  if (Status st = save_map(dir / "world.yaml", world_as_map(s.world)); !st) return st.error();
  if (Status st = write_text(dir / "trees.txt", trees_txt(s.world)); !st) return st.error();
  if (Status st = write_session_yaml(dir, "map.yaml", s.initial_pose); !st) return st.error();
  if (Status st = write_tum(dir / "odometry.tum", s.run.odometry); !st) return st.error();
  if (Status st = write_tum(dir / "groundtruth.tum", s.run.groundtruth); !st) return st.error();

  WrittenSession written;
  std::vector<ScanEntry> entries;
  const ScanRenderer renderer(s);
  std::optional<FrameOutput> frames;
  if (s.options.frames.enabled) {
    auto created = FrameOutput::create(s, dir);
    if (!created) return created.error();
    frames.emplace(std::move(*created));
  }
  for (std::size_t i = 0; i < s.run.scans.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%04zu.ply", i);
    const fs::path ply = fs::absolute(dir / "scans" / name);
    const OmniScan scan = to_omni_scan(s.run.scans[i].t, renderer.render(i));
    if (Status st = write_ply(ply, scan, PlyEncoding::kBinaryLittleEndian, s.options.write_classifier); !st) {
      return st.error();
    }
    written.points_per_scan.push_back(scan.points.size());
    entries.push_back({scan.t, ply});
    if (frames) {
      if (Status st = frames->write_scan(i); !st) return st.error();
    }
    if (progress) progress(i + 1, s.run.scans.size());
  }
  if (Status st = write_scans_txt(dir, entries); !st) return st.error();
  if (frames) {
    if (Status st = frames->finish(); !st) return st.error();
    written.frames = frames->frames_written();
  }
  if (Status st = write_text(dir / "truth.yaml", truth_yaml(s, written)); !st) return st.error();
  return written;
}

Result<WrittenSession> write_simulated_session(const SimulatedSession& s, const fs::path& out_arg, bool force,
                                               const ScanProgress& progress) {
  std::error_code ec;
  // "session/" names the folder "session", not an empty name inside it.
  fs::path out = fs::absolute(out_arg, ec).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();
  const bool exists = fs::exists(out, ec);
  if (exists && !fs::is_directory(out, ec)) return Error{out.string() + ": exists and is not a folder"};
  if (exists && !fs::is_empty(out, ec) && !force) {
    return Error{out.string() + ": folder is not empty (use --force to replace it)"};
  }
  const fs::path tmp = temporary_sibling(out);
  auto written = write_session_files(s, tmp, progress);
  if (!written) {
    fs::remove_all(tmp, ec);
    return written.error();
  }
  // Replace the target only now that the whole session is on disk.
  if (exists) {
    fs::remove_all(out, ec);
    if (ec) {
      fs::remove_all(tmp, ec);
      return Error{out.string() + ": cannot replace the existing folder: " + ec.message()};
    }
  }
  fs::rename(tmp, out, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove_all(tmp, ec);
    return Error{out.string() + ": cannot move the session into place: " + reason};
  }
  return written;
}

}  // namespace lineloc::sim

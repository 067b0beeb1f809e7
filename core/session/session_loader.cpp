// load_session: reads and cross-checks every text file of a session folder (DESIGN.md §5). All or nothing:
// the first problem found is returned with its file, line and reason, and no partial Session escapes.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include "core/session/session.hpp"

namespace lineloc {
namespace fs = std::filesystem;
namespace {

// Shortest text that reads back to `v`: messages show times as the file wrote them.
std::string shortest(double v) {
  char buf[400];
  return std::string(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
}

std::string where(const fs::path& file, int line) {
  return file.string() + ":" + std::to_string(line) + ": ";
}
std::string where(const fs::path& file, const YAML::Node& node) { return where(file, node.Mark().line + 1); }

// Map keys are scalars in any sane file; a complex key gets a readable error instead of an exception.
Result<std::string> key_of(const fs::path& file, const YAML::Node& key) {
  if (!key.IsScalar()) return Error{where(file, key) + "expected a plain key"};
  return key.Scalar();
}

bool file_exists(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// ---- session.yaml ---------------------------------------------------------------------------------------

Result<double> yaml_number(const fs::path& file, const std::string& key_path, const YAML::Node& node) {
  double v = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
    return Error{where(file, node) + key_path + ": expected a number"};
  }
  if (!std::isfinite(v)) return Error{where(file, node) + key_path + ": must be a finite number"};
  return v;
}

Result<InitialPose> parse_initial_pose(const fs::path& file, const YAML::Node& node) {
  if (!node.IsMap()) {
    return Error{where(file, node) +
                 "initial_pose: expected a mapping {x, y, sigma_xy, theta?, sigma_theta?}"};
  }
  InitialPose pose;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    auto key_or = key_of(file, kv.first);
    if (!key_or) return key_or.error();
    const std::string& key = *key_or;
    const std::string key_path = "initial_pose." + key;
    if (!seen.insert(key).second) return Error{where(file, kv.first) + key_path + ": duplicate key"};
    auto v = yaml_number(file, key_path, kv.second);
    if (key == "x" || key == "y" || key == "sigma_xy" || key == "theta" || key == "sigma_theta") {
      if (!v) return v.error();
    }
    if (key == "x") {
      pose.x = *v;
    } else if (key == "y") {
      pose.y = *v;
    } else if (key == "sigma_xy") {
      if (*v < 0) return Error{where(file, kv.second) + key_path + ": must not be negative"};
      pose.sigma_xy = *v;
    } else if (key == "theta") {
      pose.theta = *v;
    } else if (key == "sigma_theta") {
      if (*v < 0) return Error{where(file, kv.second) + key_path + ": must not be negative"};
      pose.sigma_theta = *v;
    } else {
      return Error{where(file, kv.first) + key_path +
                   ": unknown key (expected x, y, sigma_xy, theta, sigma_theta)"};
    }
  }
  for (const char* required : {"x", "y", "sigma_xy"}) {
    if (!seen.count(required)) {
      return Error{where(file, node) + "initial_pose." + required +
                   ": missing (x, y and sigma_xy are required)"};
    }
  }
  if (pose.sigma_theta && !pose.theta) {
    return Error{where(file, node) + "initial_pose.sigma_theta: given without theta (omit both when the " +
                 "orientation is unknown)"};
  }
  return pose;
}

// Fills map_path and initial_pose of `session` from a parsed session.yaml.
Status parse_session_root(const fs::path& file, const YAML::Node& root, Session& session) {
  if (!root.IsMap())
    return Error{where(file, 1) + "expected a mapping with lineloc_session, map, initial_pose"};

  std::optional<YAML::Node> version, map;
  std::set<std::string> seen;
  for (const auto& kv : root) {
    auto key_or = key_of(file, kv.first);
    if (!key_or) return key_or.error();
    const std::string& key = *key_or;
    if (!seen.insert(key).second) return Error{where(file, kv.first) + key + ": duplicate key"};
    if (key == "lineloc_session") {
      version = kv.second;
    } else if (key == "map") {
      map = kv.second;
    } else if (key == "initial_pose") {
      auto pose = parse_initial_pose(file, kv.second);
      if (!pose) return pose.error();
      session.initial_pose = *pose;
    } else {
      return Error{where(file, kv.first) + key +
                   ": unknown key (expected lineloc_session, map, initial_pose)"};
    }
  }
  if (!version) return Error{file.string() + ": lineloc_session: missing (not a lineloc session file?)"};
  int v = 0;
  if (!version->IsScalar() || !YAML::convert<int>::decode(*version, v)) {
    return Error{where(file, *version) + "lineloc_session: expected an integer version"};
  }
  if (v != 1) {
    return Error{where(file, *version) + "lineloc_session: unknown version " + std::to_string(v) +
                 " (this build reads version 1)"};
  }
  if (!map) return Error{file.string() + ": map: missing (path of the map, relative to the session folder)"};
  if (!map->IsScalar() || map->Scalar().empty()) {
    return Error{where(file, *map) + "map: expected a path relative to the session folder"};
  }
  session.map_path = (session.dir / map->Scalar()).lexically_normal();
  if (!file_exists(session.map_path)) {
    return Error{where(file, *map) + "map: " + session.map_path.string() + " does not exist"};
  }
  return ok_status();
}

Status parse_session_yaml(const fs::path& file, Session& session) {
  if (!file_exists(file)) return Error{file.string() + ": missing (not a lineloc session folder?)"};
  try {
    return parse_session_root(file, YAML::LoadFile(file.string()), session);
  } catch (const YAML::Exception& e) {  // syntax errors, and anything yaml-cpp throws while walking
    return Error{where(file, e.mark.line + 1) + "malformed YAML: " + e.msg};
  }
}

// ---- scans.txt and frames.txt ---------------------------------------------------------------------------

// Whitespace-separated fields of one line with any '#' comment removed.
std::vector<std::string> fields_of(std::string line) {
  if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
  std::istringstream in(line);
  std::vector<std::string> fields;
  for (std::string f; in >> f;) fields.push_back(f);
  return fields;
}

Result<double> parse_real(const std::string& token, const char* column) {
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) {
    return Error{std::string(column) + ": '" + token + "' is not a number"};
  }
  if (!std::isfinite(v)) return Error{std::string(column) + ": '" + token + "' is not a finite number"};
  return v;
}

Result<int> parse_integer(const std::string& token, const char* column) {
  int v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) {
    return Error{std::string(column) + ": '" + token + "' is not an integer"};
  }
  return v;
}

// Calls `per_line(line_no, fields)` for every non-empty line; stops at the first error.
template <typename PerLine>
Status for_each_line(const fs::path& file, PerLine per_line) {
  std::ifstream in(file);
  if (!in) return Error{file.string() + ": cannot open (missing or unreadable)"};
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const auto fields = fields_of(line);
    if (fields.empty()) continue;
    if (Status s = per_line(line_no, fields); !s) return s;
  }
  if (in.bad()) return Error{file.string() + ": read error"};
  return ok_status();
}

// `line_of_scan` receives the line each scan came from, for later cross-checks.
Result<std::vector<ScanEntry>> read_scans_txt(const fs::path& dir, const fs::path& file,
                                              std::vector<int>& line_of_scan) {
  std::vector<ScanEntry> scans;
  Status s = for_each_line(file, [&](int line_no, const std::vector<std::string>& f) -> Status {
    if (f.size() > 2) {
      return Error{where(file, line_no) + "expected 't [relative/path.ply]', found " +
                   std::to_string(f.size()) + " columns"};
    }
    auto t = parse_real(f[0], "t");
    if (!t) return Error{where(file, line_no) + t.error().message};
    if (!scans.empty() && *t < scans.back().t) {
      return Error{where(file, line_no) + "time goes backwards (t = " + f[0] + " after " +
                   shortest(scans.back().t) + ")"};
    }
    ScanEntry entry{*t, std::nullopt};
    if (f.size() == 2) {
      entry.ply = (dir / f[1]).lexically_normal();
      if (!file_exists(*entry.ply)) {
        return Error{where(file, line_no) + "PLY file " + entry.ply->string() + " does not exist"};
      }
    }
    scans.push_back(std::move(entry));
    line_of_scan.push_back(line_no);
    return ok_status();
  });
  if (!s) return s.error();
  return scans;
}

Result<std::vector<FrameEntry>> read_frames_txt(const fs::path& dir, const fs::path& file,
                                                std::size_t n_scans) {
  std::vector<FrameEntry> frames;
  Status s = for_each_line(file, [&](int line_no, const std::vector<std::string>& f) -> Status {
    const std::string at = where(file, line_no);
    if (f.size() != 6) {
      return Error{at + "expected 6 columns (t scan view pan_deg tilt_deg relative/path), found " +
                   std::to_string(f.size())};
    }
    FrameEntry frame;
    auto t = parse_real(f[0], "t");
    auto scan = parse_integer(f[1], "scan");
    auto view = parse_integer(f[2], "view");
    auto pan = parse_real(f[3], "pan_deg");
    auto tilt = parse_real(f[4], "tilt_deg");
    for (const Error* e :
         {t ? nullptr : &t.error(), scan ? nullptr : &scan.error(), view ? nullptr : &view.error(),
          pan ? nullptr : &pan.error(), tilt ? nullptr : &tilt.error()}) {
      if (e) return Error{at + e->message};
    }
    if (*scan < 0 || static_cast<std::size_t>(*scan) >= n_scans) {
      return Error{at + "scan " + f[1] + " does not exist (scans.txt has " + std::to_string(n_scans) +
                   " scans, numbered from 0)"};
    }
    if (*view < 0 || *view > 5) return Error{at + "view " + f[2] + " is outside 0..5"};
    if (!frames.empty() && *t < frames.back().t) {
      return Error{at + "time goes backwards (t = " + f[0] + " after " + shortest(frames.back().t) + ")"};
    }
    frame = {*t, *scan, *view, *pan, *tilt, (dir / f[5]).lexically_normal()};
    if (!file_exists(frame.image)) return Error{at + "image " + frame.image.string() + " does not exist"};
    frames.push_back(std::move(frame));
    return ok_status();
  });
  if (!s) return s.error();
  return frames;
}

}  // namespace

Result<Session> load_session(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error{dir.string() + ": not a session folder (no such directory)"};
  Session session;
  session.dir = fs::absolute(dir, ec).lexically_normal();
  if (ec) return Error{dir.string() + ": cannot resolve path: " + ec.message()};

  if (Status s = parse_session_yaml(session.dir / "session.yaml", session); !s) return s.error();

  const fs::path odometry = session.dir / "odometry.tum";
  if (!file_exists(odometry)) return Error{odometry.string() + ": missing (every session needs odometry)"};
  auto odom = read_tum(odometry);
  if (!odom) return odom.error();
  session.odometry = std::move(*odom);

  const fs::path scans_txt = session.dir / "scans.txt";
  if (!file_exists(scans_txt)) return Error{scans_txt.string() + ": missing (every session lists its scans)"};
  std::vector<int> line_of_scan;
  auto scans = read_scans_txt(session.dir, scans_txt, line_of_scan);
  if (!scans) return scans.error();
  session.scans = std::move(*scans);

  if (const fs::path gt = session.dir / "groundtruth.tum"; fs::exists(gt, ec)) {
    auto poses = read_tum(gt);
    if (!poses) return poses.error();
    session.groundtruth = std::move(*poses);
  }

  const fs::path frames_txt = session.dir / "frames.txt";
  if (fs::exists(frames_txt, ec)) {
    auto frames = read_frames_txt(session.dir, frames_txt, session.scans.size());
    if (!frames) return frames.error();
    session.frames = std::move(*frames);
  }
  // A scan without a PLY is built from its frames, so it must have some.
  std::vector<bool> has_frames(session.scans.size(), false);
  for (const FrameEntry& f : session.frames) has_frames[f.scan] = true;
  for (std::size_t i = 0; i < session.scans.size(); ++i) {
    if (!session.scans[i].ply && !has_frames[i]) {
      return Error{where(scans_txt, line_of_scan[i]) + "scan " + std::to_string(i) +
                   " has no PLY path and frames.txt has no frames for it"};
    }
  }

  if (const fs::path camera = session.dir / "camera.yaml"; fs::exists(camera, ec))
    session.camera_yaml = camera;
  return session;
}

}  // namespace lineloc

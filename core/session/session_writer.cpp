// Writers for session.yaml and scans.txt, the inverse of load_session: what they write loads back unchanged
// (paths relative to the session folder, numbers with enough digits to round-trip exactly).
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <system_error>

#include "core/session/session.hpp"

namespace lineloc {
namespace fs = std::filesystem;
namespace {

std::string exact_shortest(double v) {
  char buf[400];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

// `p` relative to `dir` when both can be related (same root), otherwise `p` itself.
fs::path relative_to(const fs::path& dir, const fs::path& p) {
  if (p.is_relative()) return p.lexically_normal();
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  const fs::path target = fs::weakly_canonical(p, ec);
  if (ec) return p;
  const fs::path rel = target.lexically_relative(base);
  return rel.empty() ? p : rel;
}

// Scalar text exactly as YAML needs it (quoted when the path would otherwise parse as something else).
std::string yaml_scalar(const std::string& s) {
  YAML::Emitter e;
  e << s;
  return e.c_str();
}

Status write_text(const fs::path& path, const std::string& text) {
  std::error_code ec;
  if (!fs::is_directory(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec)) {
    return Error{path.string() + ": the folder does not exist"};
  }
  std::ofstream out(path, std::ios::trunc);
  if (!out) return Error{path.string() + ": cannot create file"};
  out << text;
  out.flush();
  if (!out) return Error{path.string() + ": write failed (disk full?)"};
  return ok_status();
}

}  // namespace

Status write_session_yaml(const fs::path& dir, const fs::path& map_relative,
                          const std::optional<InitialPose>& initial_pose) {
  const fs::path file = dir / "session.yaml";
  const std::string map = relative_to(dir, map_relative).generic_string();
  if (map.empty()) return Error{file.string() + ": map path is empty"};
  std::string text = "lineloc_session: 1\nmap: " + yaml_scalar(map) + "\n";
  if (initial_pose) {
    const InitialPose& p = *initial_pose;
    for (double v : {p.x, p.y, p.sigma_xy, p.theta.value_or(0), p.sigma_theta.value_or(0)}) {
      if (!std::isfinite(v)) return Error{file.string() + ": initial_pose has a non-finite value"};
    }
    if (p.sigma_theta && !p.theta)
      return Error{file.string() + ": initial_pose has sigma_theta without theta"};
    text += "# metres; theta and sigma_theta in radians (absent = orientation unknown)\n";
    text += "initial_pose: {x: " + exact_shortest(p.x) + ", y: " + exact_shortest(p.y) +
            ", sigma_xy: " + exact_shortest(p.sigma_xy);
    if (p.theta) text += ", theta: " + exact_shortest(*p.theta);
    if (p.sigma_theta) text += ", sigma_theta: " + exact_shortest(*p.sigma_theta);
    text += "}\n";
  }
  return write_text(file, text);
}

Status write_scans_txt(const fs::path& dir, const std::vector<ScanEntry>& scans) {
  const fs::path file = dir / "scans.txt";
  std::string text = "# t [relative/path.ply]\n";
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const ScanEntry& s = scans[i];
    if (!std::isfinite(s.t))
      return Error{file.string() + ": scan " + std::to_string(i) + " has a non-finite t"};
    if (i > 0 && s.t < scans[i - 1].t) {
      return Error{file.string() + ": scan " + std::to_string(i) + " goes back in time"};
    }
    char buf[400];
    text.append(buf, std::to_chars(buf, buf + sizeof(buf), s.t, std::chars_format::fixed).ptr);
    if (s.ply) {
      const std::string rel = relative_to(dir, *s.ply).generic_string();
      // scans.txt is whitespace-separated; such a path could not be read back.
      if (rel.find_first_of(" \t#") != std::string::npos) {
        return Error{file.string() + ": scan " + std::to_string(i) + " path '" + rel +
                     "' contains whitespace or '#'"};
      }
      text += ' ' + rel;
    }
    text += '\n';
  }
  return write_text(file, text);
}

}  // namespace lineloc

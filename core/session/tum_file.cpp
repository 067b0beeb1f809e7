// TUM trajectory files ("t x y z qx qy qz qw"), the format evo and the TUM RGB-D tools read. Only the planar
// part is kept: x, y and the yaw of the quaternion; z, roll and pitch are dropped on reading and written as
// zero.
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "core/session/session.hpp"

namespace lineloc {
namespace {

constexpr int kTumColumns = 8;

std::string tum_where(const std::filesystem::path& path, int line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

// Parses one whole token as a finite double; the error names the column so a user can find it.
Result<double> parse_column(std::string_view token, const char* column) {
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) {
    return Error{std::string("column ") + column + ": '" + std::string(token) + "' is not a number"};
  }
  if (!std::isfinite(v)) {
    return Error{std::string("column ") + column + ": '" + std::string(token) + "' is not a finite number"};
  }
  return v;
}

// Yaw of a (not necessarily unit) quaternion. Written with the squared norm instead of the usual "1 - ..."
// so that slightly denormalized quaternions, as files often hold, still give the right angle.
double quaternion_yaw(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), qw * qw + qx * qx - qy * qy - qz * qz);
}

// Shortest text that reads back to the same double, in fixed notation (no exponent, which some TUM readers
// choke on). Timestamps are unix seconds, so anything coarser would lose sub-microsecond stamps.
std::string exact_fixed(double v) {
  char buf[400];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed);
  return std::string(buf, res.ptr);
}

}  // namespace

Result<std::vector<StampedPose>> read_tum(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Error{path.string() + ": cannot open trajectory file (missing or unreadable)"};
  static const char* kNames[kTumColumns] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};

  std::vector<StampedPose> poses;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string tok; fields >> tok;) tokens.push_back(tok);
    if (tokens.empty()) continue;
    if (tokens.size() != kTumColumns) {
      return Error{tum_where(path, line_no) + "expected 8 columns (t x y z qx qy qz qw), found " +
                   std::to_string(tokens.size())};
    }
    double v[kTumColumns];
    for (int i = 0; i < kTumColumns; ++i) {
      auto parsed = parse_column(tokens[i], kNames[i]);
      if (!parsed) return Error{tum_where(path, line_no) + parsed.error().message};
      v[i] = *parsed;
    }
    const double qnorm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    if (qnorm < 1e-9) return Error{tum_where(path, line_no) + "quaternion has zero length"};
    if (!poses.empty() && v[0] < poses.back().t) {
      return Error{tum_where(path, line_no) + "time goes backwards (" + exact_fixed(v[0]) + " after " +
                   exact_fixed(poses.back().t) + ")"};
    }
    poses.push_back({v[0], Pose2{v[1], v[2], quaternion_yaw(v[4], v[5], v[6], v[7])}});
  }
  if (in.bad()) return Error{path.string() + ": read error after line " + std::to_string(line_no)};
  return poses;
}

Status write_tum(const std::filesystem::path& path, const std::vector<StampedPose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const StampedPose& p = poses[i];
    if (!std::isfinite(p.t) || !std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) ||
        !std::isfinite(p.pose.theta)) {
      return Error{path.string() + ": pose " + std::to_string(i) + " has a non-finite value"};
    }
    if (i > 0 && p.t < poses[i - 1].t) {
      return Error{path.string() + ": pose " + std::to_string(i) + " goes back in time (" + exact_fixed(p.t) +
                   " after " + exact_fixed(poses[i - 1].t) + ")"};
    }
  }
  std::ofstream out(path, std::ios::trunc);
  if (!out) return Error{path.string() + ": cannot create trajectory file"};
  out << "# timestamp x y z qx qy qz qw\n";
  for (const StampedPose& p : poses) {
    // A pure rotation about z: q = (0, 0, sin(theta/2), cos(theta/2)).
    const double half = 0.5 * p.pose.theta;
    out << exact_fixed(p.t) << ' ' << exact_fixed(p.pose.x) << ' ' << exact_fixed(p.pose.y) << " 0 0 0 "
        << exact_fixed(std::sin(half)) << ' ' << exact_fixed(std::cos(half)) << '\n';
  }
  out.flush();
  if (!out) return Error{path.string() + ": write failed (disk full?)"};
  return ok_status();
}

}  // namespace lineloc

// frames.txt read and written on its own, for frame folders that are not (yet) a whole session.
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/camera/raw_frame_file.hpp"

namespace lineloc {
namespace {

bool parse_number(const std::string& token, double& v) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(v);
}

Result<FrameEntry> parse_frame_line(const std::filesystem::path& dir, const std::vector<std::string>& f) {
  if (f.size() != 6) {
    return Error{"expected 6 columns (t scan view pan_deg tilt_deg relative/path), found " +
                 std::to_string(f.size())};
  }
  double t = 0, scan = 0, view = 0, pan = 0, tilt = 0;
  if (!parse_number(f[0], t) || !parse_number(f[1], scan) || !parse_number(f[2], view) ||
      !parse_number(f[3], pan) || !parse_number(f[4], tilt)) {
    return Error{"t, scan, view, pan_deg and tilt_deg must be numbers"};
  }
  if (scan != std::floor(scan) || view != std::floor(view) || scan < 0 || view < 0 || view > 5) {
    return Error{"scan must be an integer >= 0 and view an integer in 0..5"};
  }
  return FrameEntry{t,    static_cast<int>(scan),         static_cast<int>(view), pan,
                    tilt, (dir / f[5]).lexically_normal()};
}

}  // namespace

Result<std::vector<FrameEntry>> read_frame_index(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "frames.txt";
  std::ifstream in(file);
  if (!in) return Error{file.string() + ": cannot open"};
  std::vector<FrameEntry> frames;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> f;
    for (std::string w; words >> w;) f.push_back(w);
    if (f.empty()) continue;
    auto entry = parse_frame_line(dir, f);
    const std::string at = file.string() + ":" + std::to_string(line_no) + ": ";
    if (!entry) return Error{at + entry.error().message};
    if (!frames.empty() && entry->t < frames.back().t) return Error{at + "time goes backwards"};
    frames.push_back(std::move(*entry));
  }
  return frames;
}

Status write_frame_index(const std::filesystem::path& dir, const std::vector<FrameEntry>& frames) {
  const std::filesystem::path file = dir / "frames.txt";
  std::ofstream out(file);
  out << "# t scan view pan_deg tilt_deg relative/path (DESIGN.md §5)\n";
  out.precision(17);
  for (const FrameEntry& f : frames) {
    out << f.t << ' ' << f.scan << ' ' << f.view << ' ' << f.pan_deg << ' ' << f.tilt_deg << ' '
        << f.image.lexically_relative(dir).generic_string() << '\n';
  }
  out.close();
  if (!out) return Error{file.string() + ": write failed"};
  return ok_status();
}

}  // namespace lineloc

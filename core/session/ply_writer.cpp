// PLY 1.0 writer for omnidirectional scans: exactly the layout read_ply and the session format expect
// (element vertex, float x y z, optional float building). Points that read_ply would reject are refused here,
// so a written session always loads.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

#include "core/session/session.hpp"

namespace lineloc {
namespace {

void append_little_endian(std::string& out, float v) {
  auto bytes = std::bit_cast<std::array<char, sizeof(float)>>(v);
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

// Shortest decimal text that reads back to the same float.
void append_ascii(std::string& out, float v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, res.ptr);
}

}  // namespace

Status write_ply(const std::filesystem::path& path, const OmniScan& scan, PlyEncoding encoding,
                 bool with_building) {
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const ScanPoint& p = scan.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return Error{path.string() + ": point " + std::to_string(i) + " has a non-finite coordinate"};
    }
    if (with_building && !(p.building >= 0.0f && p.building <= 1.0f)) {
      return Error{path.string() + ": point " + std::to_string(i) +
                   " has building = " + std::to_string(p.building) + " outside [0, 1]"};
    }
  }

  const bool binary = encoding == PlyEncoding::kBinaryLittleEndian;
  std::string out = "ply\n";
  out += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  out += "comment lineloc omnidirectional scan, robot base frame (x forward, y left, z up, metres)\n";
  out += "element vertex " + std::to_string(scan.points.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (with_building) out += "property float building\n";
  out += "end_header\n";

  const std::size_t fields = with_building ? 4 : 3;
  out.reserve(out.size() + scan.points.size() * fields * (binary ? 4 : 12));
  for (const ScanPoint& p : scan.points) {
    const float values[4] = {p.x, p.y, p.z, p.building};
    for (std::size_t k = 0; k < fields; ++k) {
      if (binary) {
        append_little_endian(out, values[k]);
      } else {
        if (k > 0) out += ' ';
        append_ascii(out, values[k]);
      }
    }
    if (!binary) out += '\n';
  }

  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return Error{path.string() + ": cannot create PLY file"};
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  file.flush();
  if (!file) return Error{path.string() + ": write failed (disk full?)"};
  return ok_status();
}

}  // namespace lineloc

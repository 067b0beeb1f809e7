#include "core/camera/raw_frame_file.hpp"

#include <cctype>
#include <charconv>
#include <fstream>

namespace lineloc {
namespace {

// Cursor over the header bytes: PNM separates tokens by whitespace and allows '#' comments to end of line.
struct HeaderCursor {
  std::span<const uint8_t> s;
  std::size_t i = 0;

  void skip_space_and_comments() {
    while (i < s.size()) {
      if (s[i] == '#') {
        while (i < s.size() && s[i] != '\n') ++i;
      } else if (std::isspace(s[i])) {
        ++i;
      } else {
        return;
      }
    }
  }
  bool number(int& v) {
    skip_space_and_comments();
    const char* b = reinterpret_cast<const char*>(s.data()) + i;
    const char* e = reinterpret_cast<const char*>(s.data()) + s.size();
    const auto [end, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || end == b) return false;
    i += static_cast<std::size_t>(end - b);
    return true;
  }
};

}  // namespace

Result<RawFrameFileHeader> parse_raw_frame_header(std::span<const uint8_t> head) {
  if (head.size() < 2 || head[0] != 'P' || (head[1] != '5' && head[1] != '6')) {
    return Error{"not a binary PNM raw frame (expected P5 or P6 magic)"};
  }
  HeaderCursor c{head.first(std::min(head.size(), kMaxRawFrameHeaderBytes)), 2};
  int width = 0, height = 0, maxval = 0;
  if (!c.number(width) || !c.number(height) || !c.number(maxval)) {
    return Error{"PNM header: width, height and maxval expected within the first " +
                 std::to_string(kMaxRawFrameHeaderBytes) + " bytes"};
  }
  if (c.i >= c.s.size() || !std::isspace(c.s[c.i])) return Error{"PNM header: no whitespace after maxval"};
  RawFrameFileHeader h;
  h.coding = head[1] == '6' ? ColourCoding::kRgb8 : ColourCoding::kRaw16;
  const int expected_max = head[1] == '6' ? 255 : 65535;
  if (maxval != expected_max) {
    return Error{std::string("PNM header: ") + (head[1] == '6' ? "P6" : "P5") + " raw frame needs maxval " +
                 std::to_string(expected_max) + ", found " + std::to_string(maxval)};
  }
  if (width <= 0 || height <= 0) return Error{"PNM header: width and height must be positive"};
  h.width = width;
  h.height = height;
  h.header_bytes = c.i + 1;
  return h;
}

std::string raw_frame_header(ColourCoding coding, int width, int height) {
  const bool rgb = coding == ColourCoding::kRgb8;
  return std::string(rgb ? "P6\n" : "P5\n") + std::to_string(width) + " " + std::to_string(height) +
         (rgb ? "\n255\n" : "\n65535\n");
}

Status write_raw_frame_file(const std::filesystem::path& path, ColourCoding coding, int width, int height,
                            std::span<const uint8_t> bytes) {
  const RawFrameLayout layout{coding, width, height, default_sensor_map(coding)};
  if (bytes.size() != expected_frame_bytes(layout)) {
    return Error{path.string() + ": " + std::to_string(bytes.size()) + " bytes given, a " +
                 to_string(coding) + " " + std::to_string(width) + "x" + std::to_string(height) +
                 " frame file holds exactly " + std::to_string(expected_frame_bytes(layout))};
  }
  std::ofstream out(path, std::ios::binary);
  const std::string header = raw_frame_header(coding, width, height);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return Error{path.string() + ": write failed"};
  return ok_status();
}

Result<RawFrameFile> read_raw_frame_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  std::vector<uint8_t> all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto header = parse_raw_frame_header(all);
  if (!header) return Error{path.string() + ": " + header.error().message};
  const RawFrameLayout layout{header->coding, header->width, header->height,
                              default_sensor_map(header->coding)};
  const std::size_t want = expected_frame_bytes(layout);
  if (all.size() - header->header_bytes != want) {
    return Error{path.string() + ": " + std::to_string(all.size() - header->header_bytes) +
                 " pixel bytes after the header, expected " + std::to_string(want)};
  }
  RawFrameFile file{*header,
                    std::vector<uint8_t>(all.begin() + static_cast<long>(header->header_bytes), all.end())};
  return file;
}

}  // namespace lineloc

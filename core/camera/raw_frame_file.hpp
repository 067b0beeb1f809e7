// Raw XB3 frames on disk (DESIGN.md §5, SESSION/frames/*.ppm|pgm): the camera's bytes untouched behind a
// binary PNM header, RGB8 as P6 (maxval 255) and the 16-bit codings as P5 (maxval 65535). The header makes
// each file self-describing; the index of frames is frames.txt ("t scan view pan_deg tilt_deg path").
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/camera/raw_frame_layout.hpp"
#include "core/common/result.hpp"
#include "core/session/session.hpp"

namespace lineloc {

struct RawFrameFileHeader {
  ColourCoding coding = ColourCoding::kRgb8;  // P5 files are reported as RAW16 (MONO16 has the same bytes)
  int width = 0;
  int height = 0;
  std::size_t header_bytes = 0;  // offset of the first pixel byte
};

// Longest header this code writes or accepts, comments included; read this many bytes and parse them.
inline constexpr std::size_t kMaxRawFrameHeaderBytes = 256;

// Parses the PNM header at the start of `head`. Allocates only to describe a failure.
Result<RawFrameFileHeader> parse_raw_frame_header(std::span<const uint8_t> head);

// "P6\n1280 960\n255\n" or "P5\n1280 960\n65535\n".
std::string raw_frame_header(ColourCoding coding, int width, int height);

// Writes header and bytes; `bytes` must hold exactly expected_frame_bytes of that size and coding.
Status write_raw_frame_file(const std::filesystem::path& path, ColourCoding coding, int width, int height,
                            std::span<const uint8_t> bytes);

// Reads a whole frame file (for tools and tests; the replay camera reads into its pool instead).
struct RawFrameFile {
  RawFrameFileHeader header;
  std::vector<uint8_t> bytes;
};
Result<RawFrameFile> read_raw_frame_file(const std::filesystem::path& path);

// frames.txt without the session around it: "t scan view pan_deg tilt_deg relative/path" per line, '#'
// comments; paths are resolved against `dir`. Errors name the file and line.
Result<std::vector<FrameEntry>> read_frame_index(const std::filesystem::path& dir);
Status write_frame_index(const std::filesystem::path& dir, const std::vector<FrameEntry>& frames);

}  // namespace lineloc

// Splits a raw XB3 frame into one 8-bit Bayer plane per sensor. This is only the frame layout; debayering
// and rectification build on these planes (DESIGN.md §3, the stereo issue).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/camera/raw_frame_layout.hpp"
#include "core/common/result.hpp"

namespace lineloc {

// Per-sensor Bayer mosaics, row-major, width bytes per row. Reused across frames: deinterleave_frame
// resizes the planes only when the layout grows, so a steady stream of equal frames does not allocate.
struct BayerPlanes {
  int width = 0;
  int height = 0;
  int count = 0;                   // planes in use: sensors_in(coding)
  std::array<Sensor, 3> sensor{};  // sensor[i] is the sensor plane i belongs to
  std::array<std::vector<uint8_t>, 3> plane;

  // The plane of `s`, or an empty span when this frame does not carry that sensor.
  std::span<const uint8_t> of(Sensor s) const;
};

// Copies byte i of every pixel of `raw` into plane i (labelled layout.sensors.byte_to_sensor[i]). Fails,
// leaving `out` unchanged, when the layout is invalid or `raw` is too small for it; bytes past
// expected_frame_bytes (packet padding) are ignored.
Status deinterleave_frame(std::span<const uint8_t> raw, const RawFrameLayout& layout, BayerPlanes& out);

}  // namespace lineloc

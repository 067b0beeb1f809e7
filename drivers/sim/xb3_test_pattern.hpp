// A known synthetic scene for the simulated XB3 until the rendered world of sim/ exists: a colour
// checkerboard on a fronto-parallel plane, seen by each sensor with its own horizontal shift (the wide pair
// further apart than the narrow one), mosaicked as GBRG and interleaved exactly as Format7 mode 3 delivers
// it. Tests compare decoded planes against test_pattern_bayer_value.
#pragma once

#include <cstdint>
#include <span>

#include "core/camera/raw_frame_layout.hpp"

namespace lineloc::drivers {

// The horizontal shift (pixels) of the pattern in each sensor's image: right 0, middle 8, left 16.
int test_pattern_shift(Sensor sensor);

// The GBRG Bayer sample of `sensor` at pixel (x, y): row 0 is G B G B..., row 1 is R G R G....
uint8_t test_pattern_bayer_value(Sensor sensor, int x, int y);

// Writes the interleaved raw frame of `layout` into `out` (at least expected_frame_bytes(layout)).
void render_test_pattern(const RawFrameLayout& layout, std::span<uint8_t> out);

}  // namespace lineloc::drivers

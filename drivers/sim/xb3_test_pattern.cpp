#include "drivers/sim/xb3_test_pattern.hpp"

namespace lineloc::drivers {

int test_pattern_shift(Sensor sensor) {
  switch (sensor) {
    case Sensor::kRight:
      return 0;
    case Sensor::kMiddle:
      return 8;
    case Sensor::kLeft:
      return 16;
  }
  return 0;
}

uint8_t test_pattern_bayer_value(Sensor sensor, int x, int y) {
  // 32-pixel squares of two colours with a slow gradient, so neighbouring squares and rows differ.
  const int u = x + test_pattern_shift(sensor);
  const bool dark = ((u / 32) + (y / 32)) % 2 == 1;
  const int ramp = (u + y) / 64;
  const int r = (dark ? 30 : 200) + ramp % 40;
  const int g = (dark ? 90 : 120) + ramp % 30;
  const int b = (dark ? 220 : 40) - ramp % 30;
  const bool even_row = y % 2 == 0, even_col = x % 2 == 0;
  const int v = even_row ? (even_col ? g : b) : (even_col ? r : g);
  return static_cast<uint8_t>(v);
}

void render_test_pattern(const RawFrameLayout& layout, std::span<uint8_t> out) {
  const int n = sensors_in(layout.coding);
  std::size_t i = 0;
  for (int y = 0; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      for (int b = 0; b < n; ++b) out[i++] = test_pattern_bayer_value(layout.sensors.byte_to_sensor[b], x, y);
    }
  }
}

}  // namespace lineloc::drivers

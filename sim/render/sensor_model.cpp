#include "sim/render/sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include "sim/render/procedural_noise.hpp"

namespace lineloc::sim {

int bayer_channel(BayerTile tile, int x, int y) {
  // The tiles by their first row, then second row; B = 0, G = 1, R = 2.
  static constexpr int kTiles[4][2][2] = {
      {{1, 0}, {2, 1}},  // GBRG
      {{1, 2}, {0, 1}},  // GRBG
      {{2, 1}, {1, 0}},  // RGGB
      {{0, 1}, {1, 2}},  // BGGR
  };
  return kTiles[static_cast<int>(tile)][y & 1][x & 1];
}

float hashed_gaussian(int x, int y, std::uint32_t stream) {
  const std::uint32_t h = hash_ints(x, y, 0x5eed, stream);
  const int sum = static_cast<int>(h & 0xffu) + static_cast<int>((h >> 8) & 0xffu) +
                  static_cast<int>((h >> 16) & 0xffu) + static_cast<int>(h >> 24);
  // Four uniform bytes: mean 510, variance 4 (256^2 - 1) / 12.
  return (static_cast<float>(sum) - 510.0f) * (1.0f / 147.8f);
}

std::uint8_t sample_sensor(float dn, const SensorNoise& noise, int x, int y, std::uint32_t stream) {
  const float signal = std::max(dn, 0.0f);
  const float variance = signal * static_cast<float>(255.0 / noise.full_well) +
                         static_cast<float>(noise.read_noise_dn * noise.read_noise_dn);
  const float v = dn + std::sqrt(variance) * hashed_gaussian(x, y, stream);
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace lineloc::sim

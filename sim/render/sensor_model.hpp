// The camera model after the optics: each sensor samples one colour per pixel through its Bayer tile,
// adds shot noise (variance proportional to the signal) and read noise, and quantises to 8 bits. The noise
// is a counter-based hash of (seed, pixel), so rows can be rendered in parallel and in any order and still
// give the same bytes for a seed.
#pragma once

#include <cstdint>

#include "core/camera/camera_description.hpp"

namespace lineloc::sim {

struct SensorNoise {
  double full_well = 6000;     // electrons at 255 DN: shot noise variance is 255 / full_well * DN
  double read_noise_dn = 1.2;  // DN, Gaussian
};

// The colour, as a BGR index (0 blue, 1 green, 2 red), that `tile` samples at pixel (x, y); the tile's
// first row is the image's even rows.
int bayer_channel(BayerTile tile, int x, int y);

// An approximately standard normal number from the hash of (x, y, stream): the sum of four uniform bytes.
float hashed_gaussian(int x, int y, std::uint32_t stream);

// `dn`: the noiseless signal in DN (any real value); returns the noisy, clamped, rounded 8-bit sample.
std::uint8_t sample_sensor(float dn, const SensorNoise& noise, int x, int y, std::uint32_t stream);

}  // namespace lineloc::sim

#include "sim/render/procedural_noise.hpp"

#include <algorithm>
#include <cmath>

namespace lineloc::sim {
namespace {

std::uint32_t lowbias32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

float quintic(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
float lerp(float a, float b, float t) { return a + (b - a) * t; }
float lattice(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed) {
  return hash_unit(x, y, z, seed) * 2.0f - 1.0f;
}

// The sum of all octaves' amplitudes, so coarse octaves keep their contrast when fine ones fade out.
float amplitude_sum(int octaves, float gain) {
  float norm = 0, amplitude = 1;
  for (int i = 0; i < octaves; ++i, amplitude *= gain) norm += amplitude;
  return norm;
}

}  // namespace

std::uint32_t hash_ints(std::int32_t a, std::int32_t b, std::int32_t c, std::uint32_t seed) {
  // One finalizer over a combination with large odd multipliers: the lattice lookups of the noise
  // functions call this for every corner, so it is kept to a single mixing round (per-pixel cost).
  const std::uint32_t h = seed * 0x9e3779b9u + static_cast<std::uint32_t>(a) * 0x8da6b343u +
                          static_cast<std::uint32_t>(b) * 0xd8163841u +
                          static_cast<std::uint32_t>(c) * 0xcb1ab31fu;
  return lowbias32(h ^ (seed >> 16));
}

float value_noise2(float x, float y, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
  const float tx = quintic(x - fx), ty = quintic(y - fy);
  const float a = lerp(lattice(ix, iy, 0, seed), lattice(ix + 1, iy, 0, seed), tx);
  const float b = lerp(lattice(ix, iy + 1, 0, seed), lattice(ix + 1, iy + 1, 0, seed), tx);
  return lerp(a, b, ty);
}

float value_noise3(float x, float y, float z, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy),
             iz = static_cast<std::int32_t>(fz);
  const float tx = quintic(x - fx), ty = quintic(y - fy), tz = quintic(z - fz);
  auto plane = [&](std::int32_t k) {
    const float a = lerp(lattice(ix, iy, k, seed), lattice(ix + 1, iy, k, seed), tx);
    const float b = lerp(lattice(ix, iy + 1, k, seed), lattice(ix + 1, iy + 1, k, seed), tx);
    return lerp(a, b, ty);
  };
  return lerp(plane(iz), plane(iz + 1), tz);
}

float octave_weight(float frequency, float footprint) {
  return std::clamp((0.5f - frequency * footprint) * 4.0f, 0.0f, 1.0f);
}

float band_limited_fbm2(float x, float y, float base_frequency, int octaves, float gain, float footprint,
                        std::uint32_t seed) {
  float sum = 0, amplitude = 1, frequency = base_frequency;
  for (int i = 0; i < octaves; ++i) {
    const float w = octave_weight(frequency, footprint);
    if (w <= 0) break;  // every finer octave is gone too
    // Each octave gets its own lattice offset so the octaves' lattice points do not line up.
    sum += w * amplitude * value_noise2(x * frequency + 17.3f * i, y * frequency - 9.1f * i, seed + i);
    amplitude *= gain;
    frequency *= 2.0f;
  }
  return sum / amplitude_sum(octaves, gain);
}

float band_limited_fbm3(float x, float y, float z, float base_frequency, int octaves, float gain,
                        float footprint, std::uint32_t seed) {
  float sum = 0, amplitude = 1, frequency = base_frequency;
  for (int i = 0; i < octaves; ++i) {
    const float w = octave_weight(frequency, footprint);
    if (w <= 0) break;
    sum +=
        w * amplitude *
        value_noise3(x * frequency + 17.3f * i, y * frequency - 9.1f * i, z * frequency + 5.7f * i, seed + i);
    amplitude *= gain;
    frequency *= 2.0f;
  }
  return sum / amplitude_sum(octaves, gain);
}

float filtered_pulse(float x, float lo, float hi, float footprint) {
  const float half = 0.5f * std::max(footprint, 1e-6f);
  const float overlap = std::min(x + half, hi) - std::max(x - half, lo);
  return std::clamp(overlap / (2.0f * half), 0.0f, 1.0f);
}

float detail_weight(float size, float footprint) {
  return std::clamp(size / std::max(footprint, 1e-6f) * 0.5f - 1.0f, 0.0f, 1.0f);
}

}  // namespace lineloc::sim

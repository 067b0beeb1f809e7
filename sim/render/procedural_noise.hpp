// Procedural texture primitives for the renderer: integer hashes, smooth value noise and fractal sums of it
// that are band-limited by the pixel footprint. Band-limiting matters for stereo: an octave finer than two
// footprints would alias into per-pixel noise that differs between the two cameras and no matcher could
// match, so such octaves fade out and leave their mean (zero) behind.
#pragma once

#include <cstdint>

namespace lineloc::sim {

// A 32-bit hash of three integers and a seed (a weighted sum through the lowbias32 finalizer): cheap and
// well enough mixed for textures and sensor noise. Pure, order-sensitive.
std::uint32_t hash_ints(std::int32_t a, std::int32_t b, std::int32_t c, std::uint32_t seed);

// The hash as a float in [0, 1).
inline float hash_unit(std::int32_t a, std::int32_t b, std::int32_t c, std::uint32_t seed) {
  return static_cast<float>(hash_ints(a, b, c, seed) >> 8) * (1.0f / 16777216.0f);
}

// Value noise with quintic interpolation, in [-1, 1], period 1 lattice.
float value_noise2(float x, float y, std::uint32_t seed);
float value_noise3(float x, float y, float z, std::uint32_t seed);

// How much of an octave of spatial frequency `frequency` (cycles per metre) survives at a pixel footprint
// of `footprint` metres: 1 up to a quarter cycle per footprint, 0 from half a cycle (Nyquist) on.
float octave_weight(float frequency, float footprint);

// Fractal sums: `octaves` octaves from `base_frequency`, each twice the frequency and `gain` times the
// amplitude of the previous, normalised so the full sum spans about [-1, 1]; octaves the footprint cannot
// resolve fade out (octave_weight).
float band_limited_fbm2(float x, float y, float base_frequency, int octaves, float gain, float footprint,
                        std::uint32_t seed);
float band_limited_fbm3(float x, float y, float z, float base_frequency, int octaves, float gain,
                        float footprint, std::uint32_t seed);

// The fraction of a box filter of width `footprint` centred on x that falls inside [lo, hi]: a pulse
// (window edge, mortar joint) rendered without aliasing.
float filtered_pulse(float x, float lo, float hi, float footprint);

// How much detail of feature size `size` metres to keep at `footprint`: 1 from four footprints up, 0 below
// two; the caller mixes the detailed pattern with its average colour by this.
float detail_weight(float size, float footprint);

}  // namespace lineloc::sim

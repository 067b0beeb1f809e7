#include "sim/common/random_streams.hpp"

namespace lineloc::sim {
namespace {

// SplitMix64 finalizer: spreads nearby inputs (seed 1, seed 2) to unrelated 64-bit states.
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// FNV-1a: a fixed, platform-independent hash of the component name (std::hash is not specified).
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

}  // namespace

Rng make_stream(std::uint64_t seed, std::string_view component, std::uint64_t index) {
  const std::uint64_t state = splitmix(splitmix(splitmix(seed) ^ fnv1a(component)) ^ index);
  std::seed_seq seq{static_cast<std::uint32_t>(state), static_cast<std::uint32_t>(state >> 32)};
  return Rng(seq);
}

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Both always consume the stream the same way, whatever sigma or p, so that e.g. a zero noise level does
// not shift the draws that follow.
double gaussian(Rng& rng, double sigma) { return sigma * std::normal_distribution<double>(0.0, 1.0)(rng); }

bool bernoulli(Rng& rng, double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }

double sample_beta(Rng& rng, double a, double b) {
  const double x = std::gamma_distribution<double>(a, 1.0)(rng);
  const double y = std::gamma_distribution<double>(b, 1.0)(rng);
  if (x + y <= 0) return 0.5;
  return x / (x + y);
}

}  // namespace lineloc::sim

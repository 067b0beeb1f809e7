#include "sim/render/surface_styles.hpp"

#include <algorithm>

#include "sim/common/random_streams.hpp"

namespace lineloc::sim {
namespace {

// A colour as BGR from RGB in [0, 1], each channel scaled by a common brightness.
cv::Vec3f bgr(double r, double g, double b, double brightness = 1.0) {
  return cv::Vec3f(static_cast<float>(std::clamp(b * brightness, 0.0, 1.0)),
                   static_cast<float>(std::clamp(g * brightness, 0.0, 1.0)),
                   static_cast<float>(std::clamp(r * brightness, 0.0, 1.0)));
}

float f(double v) { return static_cast<float>(v); }

}  // namespace

FacadeStyle make_facade_style(std::uint64_t seed, int building) {
  Rng rng = make_stream(seed, "render/facade", static_cast<std::uint64_t>(building));
  FacadeStyle s;
  const double pick = uniform(rng, 0, 1);
  s.material = pick < 0.35  ? FacadeMaterial::kConcrete
               : pick < 0.6 ? FacadeMaterial::kBrick
               : pick < 0.8 ? FacadeMaterial::kConcretePanels
                            : FacadeMaterial::kPlaster;
  const double light = uniform(rng, 0.75, 1.2);
  switch (s.material) {
    case FacadeMaterial::kConcrete:
      s.wall = bgr(0.55, 0.54, 0.50 + uniform(rng, -0.05, 0.05), light);
      break;
    case FacadeMaterial::kBrick:
      s.wall = bgr(0.55 + uniform(rng, -0.1, 0.1), 0.27 + uniform(rng, -0.05, 0.08), 0.18, light * 0.9);
      break;
    case FacadeMaterial::kConcretePanels:
      s.wall = bgr(0.62, 0.60 + uniform(rng, -0.04, 0.04), 0.55 + uniform(rng, -0.06, 0.06), light);
      break;
    case FacadeMaterial::kPlaster: {
      // Painted plaster: cream, ochre, salmon, pale blue or white.
      const int hue = static_cast<int>(uniform(rng, 0, 5));
      const double palette[5][3] = {
          {0.85, 0.80, 0.62}, {0.80, 0.62, 0.35}, {0.85, 0.58, 0.50}, {0.62, 0.72, 0.82}, {0.88, 0.88, 0.85}};
      s.wall = bgr(palette[hue][0], palette[hue][1], palette[hue][2], light * 0.85);
      break;
    }
  }
  s.trim = bgr(uniform(rng, 0.15, 0.75), uniform(rng, 0.15, 0.7), uniform(rng, 0.15, 0.7), 0.8);
  s.glass = bgr(0.10, 0.14, 0.18 + uniform(rng, 0, 0.08));
  s.windows = uniform(rng, 0, 1) < 0.9;
  s.floor_height = f(uniform(rng, 2.9, 3.8));
  s.window_pitch = f(uniform(rng, 1.8, 4.0));
  s.window_width = f(std::min(0.85 * s.window_pitch, uniform(rng, 0.8, 2.2)));
  s.window_height = f(uniform(rng, 1.0, 0.65 * s.floor_height));
  const double room = std::max(0.3, static_cast<double>(s.floor_height - s.window_height) - 0.2);
  s.sill = f(uniform(rng, 0.2, room));
  s.lit_fraction = f(uniform(rng, 0.05, 0.3));
  s.stain = f(uniform(rng, 0.08, 0.25));
  s.seed = static_cast<std::uint32_t>(rng());
  return s;
}

FacadeStyle make_free_wall_style(std::uint64_t seed, int index) {
  Rng rng = make_stream(seed, "render/free_wall", static_cast<std::uint64_t>(index));
  FacadeStyle s;
  s.material = uniform(rng, 0, 1) < 0.5 ? FacadeMaterial::kBrick : FacadeMaterial::kPlaster;
  s.wall = s.material == FacadeMaterial::kBrick ? bgr(0.5, 0.28, 0.2, uniform(rng, 0.8, 1.1))
                                                : bgr(0.7, 0.68, 0.6, uniform(rng, 0.7, 1.1));
  s.trim = bgr(0.45, 0.44, 0.42);
  s.windows = false;
  s.stain = f(uniform(rng, 0.1, 0.3));
  s.seed = static_cast<std::uint32_t>(rng());
  return s;
}

TreeStyle make_tree_style(std::uint64_t seed, int tree) {
  Rng rng = make_stream(seed, "render/tree", static_cast<std::uint64_t>(tree));
  TreeStyle s;
  const double pick = uniform(rng, 0, 1);
  const double light = uniform(rng, 0.8, 1.2);
  if (pick < 0.6) {  // green
    s.leaf_light = bgr(0.22, 0.42 + uniform(rng, -0.05, 0.08), 0.14, light);
    s.leaf_dark = bgr(0.05, 0.13, 0.05, light);
  } else if (pick < 0.88) {  // olive
    s.leaf_light = bgr(0.36, 0.40, 0.18, light);
    s.leaf_dark = bgr(0.11, 0.13, 0.05, light);
  } else {  // autumn brown
    s.leaf_light = bgr(0.48, 0.32, 0.14, light);
    s.leaf_dark = bgr(0.16, 0.09, 0.04, light);
  }
  s.bark = bgr(0.30, 0.25, 0.20, uniform(rng, 0.7, 1.2));
  s.cluster_frequency = f(uniform(rng, 1.2, 2.4));
  s.gap_threshold = f(uniform(rng, -0.35, -0.1));
  s.seed = static_cast<std::uint32_t>(rng());
  return s;
}

}  // namespace lineloc::sim

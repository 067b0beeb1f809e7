#include "sim/render/surface_albedo.hpp"

#include <algorithm>
#include <cmath>

#include "sim/render/procedural_noise.hpp"

namespace lineloc::sim {
namespace {

cv::Vec3f lerp_colour(const cv::Vec3f& a, const cv::Vec3f& b, float t) { return a + (b - a) * t; }
float smoothstep(float lo, float hi, float x) {
  const float t = std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
std::int32_t cell(float x) { return static_cast<std::int32_t>(std::floor(x)); }

// A running bond of bricks 0.23 x 0.075 m (mortar included), each brick its own tone.
cv::Vec3f brick(const FacadeStyle& s, float along, float z, float footprint) {
  constexpr float kLength = 0.23f, kCourse = 0.075f, kMortar = 0.012f;
  const cv::Vec3f mortar = s.trim * 0.4f + cv::Vec3f(0.35f, 0.36f, 0.37f);
  const float mortar_share = 1.0f - (kLength - kMortar) * (kCourse - kMortar) / (kLength * kCourse);
  const cv::Vec3f average = lerp_colour(s.wall, mortar, mortar_share);
  const float keep = detail_weight(kCourse, footprint);
  if (keep <= 0) return average;
  const std::int32_t row = cell(z / kCourse);
  const float shifted = along / kLength + 0.5f * static_cast<float>(row & 1);
  const std::int32_t col = cell(shifted);
  const float tone = 0.8f + 0.4f * hash_unit(col, row, 7, s.seed);
  const float inside =
      filtered_pulse((shifted - static_cast<float>(col)) * kLength, kMortar, kLength, footprint) *
      filtered_pulse(z - static_cast<float>(row) * kCourse, kMortar, kCourse, footprint);
  return lerp_colour(average, lerp_colour(mortar, s.wall * tone, inside), keep);
}

// Precast panels 1.2 m wide, one storey high, with dark joints.
cv::Vec3f panels(const FacadeStyle& s, float along, float z, float footprint) {
  constexpr float kWidth = 1.2f, kJoint = 0.025f;
  const float height = s.floor_height;
  const cv::Vec3f joint = s.trim * 0.5f;
  const float keep = detail_weight(kWidth * 0.5f, footprint);
  const std::int32_t col = cell(along / kWidth), row = cell(z / height);
  const float tone = 0.92f + 0.16f * hash_unit(col, row, 11, s.seed);
  const float inside = filtered_pulse(along - static_cast<float>(col) * kWidth, kJoint, kWidth, footprint) *
                       filtered_pulse(z - static_cast<float>(row) * height, kJoint, height, footprint);
  return lerp_colour(s.wall, lerp_colour(joint, s.wall * tone, inside), keep);
}

// One window of the grid: frame, two panes split by a mullion, glass dark or lit, sometimes a blind.
struct WindowCoverage {
  float window = 0;  // share of the footprint on the window (frame + glass)
  float glass = 0;   // share on the glass
};

WindowCoverage window_at(const FacadeStyle& s, float x, float lz, float footprint) {
  constexpr float kFrame = 0.07f, kMullion = 0.06f;
  const float hw = 0.5f * s.window_width;
  WindowCoverage c;
  c.window =
      filtered_pulse(x, -hw, hw, footprint) * filtered_pulse(lz, s.sill, s.sill + s.window_height, footprint);
  c.glass = filtered_pulse(x, -hw + kFrame, hw - kFrame, footprint) *
            filtered_pulse(lz, s.sill + kFrame, s.sill + s.window_height - kFrame, footprint) *
            (1.0f - filtered_pulse(x, -0.5f * kMullion, 0.5f * kMullion, footprint));
  return c;
}

cv::Vec3f with_windows(const FacadeStyle& s, const cv::Vec3f& wall, float along, float z, float length,
                       float footprint) {
  // Centre the grid on the wall, so windows never run off its ends; the ground floor has them too.
  const int count = static_cast<int>(std::floor((length - 0.6f) / s.window_pitch));
  if (count < 1 || z < s.sill * 0.5f) return wall;
  const float start = 0.5f * (length - static_cast<float>(count) * s.window_pitch);
  const float share_window = s.window_width * s.window_height / (s.window_pitch * s.floor_height);
  const cv::Vec3f glass_mean = lerp_colour(s.glass, cv::Vec3f(0.45f, 0.65f, 0.75f), s.lit_fraction);
  const cv::Vec3f average = lerp_colour(wall, lerp_colour(s.trim, glass_mean, 0.8f), share_window);
  const float keep = detail_weight(std::min(s.window_width, s.window_height) * 0.5f, footprint);
  const float u = (along - start) / s.window_pitch;
  const std::int32_t col = cell(u);
  if (col < 0 || col >= count) return wall;
  if (keep <= 0) return average;
  const std::int32_t storey = cell(z / s.floor_height);
  const float x = (u - static_cast<float>(col) - 0.5f) * s.window_pitch;
  const float lz = z - static_cast<float>(storey) * s.floor_height;
  const WindowCoverage c = window_at(s, x, lz, footprint);
  const float pick = hash_unit(col, storey, 3, s.seed);
  cv::Vec3f glass = pick < s.lit_fraction ? cv::Vec3f(0.45f, 0.68f, 0.80f) * (0.8f + pick) : s.glass;
  // Reflections: glass brightens towards the top of each pane (the sky it mirrors).
  glass *= 0.75f + 0.5f * std::clamp((lz - s.sill) / s.window_height, 0.0f, 1.0f);
  const float blind = hash_unit(col, storey, 5, s.seed);
  if (blind < 0.35f && lz > s.sill + s.window_height * (1.0f - blind * 2.0f)) glass = s.wall * 0.9f;
  const cv::Vec3f detailed = wall * (1.0f - c.window) + s.trim * (c.window - c.glass) + glass * c.glass;
  return lerp_colour(average, detailed, keep);
}

}  // namespace

cv::Vec3f facade_albedo(const FacadeStyle& s, float along, float z, float length, float footprint) {
  cv::Vec3f wall;
  switch (s.material) {
    case FacadeMaterial::kBrick:
      wall = brick(s, along, z, footprint);
      break;
    case FacadeMaterial::kConcretePanels:
      wall = panels(s, along, z, footprint);
      break;
    default:
      wall = s.wall;
      break;
  }
  // Weathering: broad stains and streaks running down (stretched vertically), plus fine grain.
  const float stain = band_limited_fbm2(along, z * 0.35f, 0.4f, 4, 0.5f, footprint, s.seed);
  const float grain = band_limited_fbm2(along, z, 6.0f, 4, 0.6f, footprint, s.seed + 101);
  const float plaster = s.material == FacadeMaterial::kPlaster ? 0.10f : 0.06f;
  wall *= 1.0f + s.stain * stain + plaster * grain;
  if (s.windows) wall = with_windows(s, wall, along, z, length, footprint);
  return wall;
}

cv::Vec3f ground_albedo(float x, float y, float clearance, float footprint, std::uint32_t seed) {
  // Zone borders wander with low-frequency noise so they do not follow the clearance grid's cells.
  const float wander = value_noise2(x * 0.15f, y * 0.15f, seed + 7);
  const float pavement = 1.0f - smoothstep(3.0f, 3.6f, clearance + 0.8f * wander);
  const float grass = smoothstep(9.0f, 11.0f, clearance + 4.0f * wander) * (1.0f - pavement);
  const float street = (1.0f - pavement) * (1.0f - grass);
  const float broad = band_limited_fbm2(x, y, 0.2f, 3, 0.5f, footprint, seed + 31);

  // Only the zones that show at this point are evaluated: the ground is a large part of every image.
  cv::Vec3f colour(0, 0, 0);
  if (street > 0 || pavement > 0) {
    const float fine = band_limited_fbm2(x, y, 3.0f, 5, 0.55f, footprint, seed);
    if (street > 0) colour += cv::Vec3f(0.27f, 0.26f, 0.25f) * (1.0f + 0.25f * fine + 0.15f * broad) * street;
    if (pavement > 0) {
      cv::Vec3f slabs = cv::Vec3f(0.50f, 0.52f, 0.54f) * (1.0f + 0.12f * fine + 0.1f * broad);
      constexpr float kSlab = 0.5f, kJoint = 0.015f;
      const float keep = detail_weight(kSlab * 0.5f, footprint);
      if (keep > 0) {
        const std::int32_t cx = cell(x / kSlab), cy = cell(y / kSlab);
        const float tone = 0.88f + 0.24f * hash_unit(cx, cy, 13, seed);
        const float inside = filtered_pulse(x - static_cast<float>(cx) * kSlab, kJoint, kSlab, footprint) *
                             filtered_pulse(y - static_cast<float>(cy) * kSlab, kJoint, kSlab, footprint);
        slabs =
            lerp_colour(slabs, slabs * (0.55f + (tone - 0.55f) * inside), keep);  // dark joints, toned slabs
      }
      colour += slabs * pavement;
    }
  }
  if (grass > 0) {
    const float tuft = band_limited_fbm2(x, y, 1.0f, 6, 0.65f, footprint, seed + 57);
    const cv::Vec3f lawn =
        lerp_colour(cv::Vec3f(0.10f, 0.36f, 0.25f), cv::Vec3f(0.16f, 0.42f, 0.42f), 0.5f + 0.5f * broad) *
        (1.0f + 0.35f * tuft);
    colour += lawn * grass;
  }
  return colour;
}

cv::Vec3f crown_albedo(const TreeStyle& s, const Eigen::Vector3f& p, float footprint, float& shade) {
  const float f = s.cluster_frequency;
  const float clusters = band_limited_fbm3(p.x(), p.y(), p.z(), f, 5, 0.6f, footprint, s.seed);
  const float hue = value_noise3(p.x() * 0.4f, p.y() * 0.4f, p.z() * 0.4f, s.seed + 3);
  // Gaps between clusters look into the shaded interior of the crown.
  shade = 0.35f + 0.65f * smoothstep(s.gap_threshold - 0.15f, s.gap_threshold + 0.15f, clusters);
  const cv::Vec3f leaf = lerp_colour(s.leaf_dark, s.leaf_light, std::clamp(0.55f + clusters, 0.0f, 1.0f));
  return leaf * (1.0f + 0.2f * hue);
}

cv::Vec3f trunk_albedo(const TreeStyle& s, float around, float z, float footprint) {
  // Bark: ridges running up the trunk (stretched along z), and knots.
  const float ridges =
      band_limited_fbm2(around * 8.0f, z * 1.2f, 1.0f, 5, 0.55f, footprint * 8.0f, s.seed + 9);
  const float knots = band_limited_fbm2(around, z, 2.0f, 3, 0.5f, footprint, s.seed + 19);
  return s.bark * (1.0f + 0.45f * ridges + 0.2f * knots);
}

cv::Vec3f sky_radiance(const Lighting& light, const Eigen::Vector3f& d, float angular_footprint) {
  const float up = std::max(d.z(), 0.0f);
  cv::Vec3f sky = lerp_colour(light.sky_horizon, light.sky_zenith, std::sqrt(up));
  if (up < 0.02f) return sky;
  // Clouds on a plane one unit above the camera: coordinates d.xy / d.z; a pixel covers about
  // angular_footprint / d.z^2 there.
  const float px = d.x() / up, py = d.y() / up;
  const float footprint = angular_footprint / (up * up);
  const float n = band_limited_fbm2(px, py, 0.6f, 5, 0.55f, footprint, light.cloud_seed);
  const float cloud = smoothstep(0.3f - light.cloud_cover, 0.6f - light.cloud_cover, n);
  const cv::Vec3f white = cv::Vec3f(0.96f, 0.95f, 0.94f) * (0.85f + 0.15f * n);
  // Clouds thin out towards the horizon where the plane is seen edge-on.
  return lerp_colour(sky, white, cloud * smoothstep(0.02f, 0.15f, up));
}

}  // namespace lineloc::sim

#include "sim/render/lighting.hpp"

#include <cmath>
#include <numbers>

#include "sim/common/random_streams.hpp"

namespace lineloc::sim {

Lighting lighting_for_scan(std::uint64_t seed, std::uint64_t scan) {
  Rng session = make_stream(seed, "render/light");
  const double azimuth = uniform(session, -std::numbers::pi, std::numbers::pi);
  const double elevation = uniform(session, 25.0, 65.0) * std::numbers::pi / 180.0;
  const double intensity = uniform(session, 0.85, 1.15);
  const double cover = uniform(session, 0.1, 0.6);
  const double warmth = uniform(session, 0.0, 1.0);  // lower, warmer sun; bluer skylight

  Rng per_scan = make_stream(seed, "render/light", scan + 1);
  const double scale = 1.0 + uniform(per_scan, -0.06, 0.06);
  const double turn = uniform(per_scan, -2.0, 2.0) * std::numbers::pi / 180.0;

  Lighting light;
  const double a = azimuth + turn;
  light.sun = Eigen::Vector3f(static_cast<float>(std::cos(a) * std::cos(elevation)),
                              static_cast<float>(std::sin(a) * std::cos(elevation)),
                              static_cast<float>(std::sin(elevation)));
  const auto s = static_cast<float>(intensity * scale);
  const auto w = static_cast<float>(warmth);
  light.sun_colour = cv::Vec3f(s * (0.92f - 0.12f * w), s * (0.97f - 0.03f * w), s * 1.0f);
  light.ambient = cv::Vec3f(0.40f + 0.04f * w, 0.38f, 0.34f - 0.02f * w);
  light.sky_zenith = cv::Vec3f(0.78f, 0.50f - 0.05f * w, 0.28f);
  light.sky_horizon = cv::Vec3f(0.96f - 0.06f * w, 0.90f, 0.84f + 0.04f * w);
  light.cloud_cover = static_cast<float>(cover);
  light.cloud_seed = static_cast<std::uint32_t>(session());
  return light;
}

}  // namespace lineloc::sim

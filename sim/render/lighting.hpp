// The light of a rendered session: a sun (direction and intensity drawn once per session from the seed),
// a sky ambient term, and a small per-scan variation (thin clouds passing, the sun moving on) so that
// consecutive scans are not lit identically. Colours are linear BGR in [0, 1].
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>

namespace lineloc::sim {

struct Lighting {
  Eigen::Vector3f sun{0.5f, 0.3f, 0.8f};  // unit vector towards the sun, world frame (z up)
  cv::Vec3f sun_colour{0.95f, 0.98f, 1.0f};
  cv::Vec3f ambient{0.42f, 0.40f, 0.36f};  // skylight: bluish; BGR order
  cv::Vec3f sky_zenith{0.75f, 0.45f, 0.25f};
  cv::Vec3f sky_horizon{0.95f, 0.88f, 0.80f};
  float cloud_cover = 0.3f;  // fraction of the sky under clouds
  std::uint32_t cloud_seed = 1;
};

// The session's light for `scan`: sun azimuth uniform, elevation 25-65 deg, intensity 0.85-1.15 and cloud
// cover drawn from (seed, "render/light"); each scan scales the sun by 1 +- 6% and turns it by up to 2 deg
// from (seed, "render/light", scan + 1).
Lighting lighting_for_scan(std::uint64_t seed, std::uint64_t scan);

}  // namespace lineloc::sim

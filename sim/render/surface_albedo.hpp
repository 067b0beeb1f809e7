// Colours of the world's surfaces as functions of the SURFACE POINT, never of the pixel: a wall by the
// position along it and the height, the ground by world x, y, a crown or trunk by its 3D point. So both
// cameras of a pair see the same texture at the same place, which is what lets stereo match it. Every
// function takes the pixel footprint on the surface (metres) and band-limits its detail by it.
// Albedos are linear BGR in [0, 1]; the renderer multiplies them by the light.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sim/render/lighting.hpp"
#include "sim/render/surface_styles.hpp"

namespace lineloc::sim {

// `along` metres from the wall's start, `z` metres above the ground, on a wall `length` metres long.
cv::Vec3f facade_albedo(const FacadeStyle& style, float along, float z, float length, float footprint);

// `clearance`: metres from the point to the nearest building or wall, which decides pavement (near the
// facades), asphalt (streets) and grass (open ground).
cv::Vec3f ground_albedo(float x, float y, float clearance, float footprint, std::uint32_t seed);

// `p`: the point relative to the crown centre. `shade` (0..1) receives how deep in a gap between leaf
// clusters the point is (1 = open foliage, lower = darker interior), for the ambient term.
cv::Vec3f crown_albedo(const TreeStyle& style, const Eigen::Vector3f& p, float footprint, float& shade);

// `around`: metres around the trunk's circumference, `z` metres above the ground.
cv::Vec3f trunk_albedo(const TreeStyle& style, float around, float z, float footprint);

// Radiance of the sky in unit direction `d` (world frame): a horizon-to-zenith gradient and clouds
// on a plane high above, so its texture depends on the direction only (it is at infinity).
// `angular_footprint`: radians per pixel.
cv::Vec3f sky_radiance(const Lighting& light, const Eigen::Vector3f& d, float angular_footprint);

}  // namespace lineloc::sim

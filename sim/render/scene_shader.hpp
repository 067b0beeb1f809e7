// Turns a first hit into radiance and a class label: looks up the object's style, evaluates its albedo at
// the surface point with the pixel's footprint, and lights it (Lambert sun on the surface normal facing the
// camera, skylight ambient, aerial haze with distance). Immutable after construction; shared by all rows.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/render/lighting.hpp"
#include "sim/render/surface_styles.hpp"
#include "sim/render/view_intersector.hpp"
#include "sim/world/clearance_grid.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim {

// CamVid class indices, so a classifier trains on rendered labels as on CamVid's.
enum class CamVidClass : std::uint8_t { kSky = 0, kBuilding = 1, kRoad = 3, kTree = 5, kFence = 7 };

CamVidClass class_of(Surface surface, int building);

class SceneShader {
 public:
  SceneShader(const World& world, std::uint64_t seed);

  const std::vector<WorldWall>& walls() const { return walls_; }
  const std::vector<Tree>& trees() const { return trees_; }

  // Radiance (linear BGR) seen along unit direction `d` from `origin` (world frame) for `hit`;
  // `angular_footprint`: radians per pixel.
  cv::Vec3f shade(const SceneHit& hit, const Eigen::Vector3d& origin, const Eigen::Vector3f& d,
                  float angular_footprint, const Lighting& light) const;

  CamVidClass label(const SceneHit& hit) const;

 private:
  float clearance(float x, float y) const;

  std::vector<WorldWall> walls_;
  std::vector<float> wall_length_;
  std::vector<FacadeStyle> wall_style_;  // per wall: its building's style, or its free wall's
  std::vector<Tree> trees_;
  std::vector<TreeStyle> tree_style_;
  ClearanceGrid ground_;  // distance to the nearest building or wall: pavement, street or lawn
  std::uint32_t ground_seed_;
};

}  // namespace lineloc::sim

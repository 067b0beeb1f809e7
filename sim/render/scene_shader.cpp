#include "sim/render/scene_shader.hpp"

#include <algorithm>
#include <cmath>

#include "sim/render/procedural_noise.hpp"
#include "sim/render/surface_albedo.hpp"

namespace lineloc::sim {
namespace {

constexpr float kHazeDistance = 1500.0f;  // metres at which 63% of the radiance is haze

ClearanceGrid ground_grid(const World& world) {
  Obstacles obstacles;
  for (const Building& b : world.buildings) obstacles.filled_polygons.push_back(b.ring);
  for (const FreeWall& w : world.free_walls) obstacles.lines.push_back(w.segment);
  const Box2 extent = world.extent.inflated(20.0);
  return ClearanceGrid(extent, choose_grid_resolution(extent, 1.0, 4e6), obstacles, false);
}

cv::Vec3f lit(const cv::Vec3f& albedo, const Eigen::Vector3f& n, float ambient_share, const Lighting& light) {
  const float sun = std::max(0.0f, n.dot(light.sun));
  return albedo.mul(light.ambient * ambient_share + light.sun_colour * sun);
}

}  // namespace

CamVidClass class_of(Surface surface, int building) {
  switch (surface) {
    case Surface::kGround:
      return CamVidClass::kRoad;
    case Surface::kWall:
      return building >= 0 ? CamVidClass::kBuilding : CamVidClass::kFence;
    case Surface::kTrunk:
    case Surface::kCrown:
      return CamVidClass::kTree;
    default:
      return CamVidClass::kSky;
  }
}

SceneShader::SceneShader(const World& world, std::uint64_t seed)
    : walls_(world.walls()),
      trees_(world.trees),
      ground_(ground_grid(world)),
      ground_seed_(static_cast<std::uint32_t>(
          hash_ints(static_cast<std::int32_t>(seed), static_cast<std::int32_t>(seed >> 32), 0, 0x67d))) {
  std::vector<FacadeStyle> buildings;
  buildings.reserve(world.buildings.size());
  for (std::size_t b = 0; b < world.buildings.size(); ++b)
    buildings.push_back(make_facade_style(seed, static_cast<int>(b)));
  int free_index = 0;
  for (const WorldWall& w : walls_) {
    wall_length_.push_back(static_cast<float>(w.segment.length()));
    wall_style_.push_back(w.building >= 0 ? buildings[static_cast<std::size_t>(w.building)]
                                          : make_free_wall_style(seed, free_index++));
  }
  for (std::size_t t = 0; t < trees_.size(); ++t)
    tree_style_.push_back(make_tree_style(seed, static_cast<int>(t)));
}

float SceneShader::clearance(float x, float y) const {
  // Bilinear between cell centres, clamped at the grid's edge.
  const double r = ground_.resolution();
  const double gx = (x - ground_.extent().min.x()) / r - 0.5, gy = (y - ground_.extent().min.y()) / r - 0.5;
  const int cx = std::clamp(static_cast<int>(std::floor(gx)), 0, ground_.cols() - 2);
  const int cy = std::clamp(static_cast<int>(std::floor(gy)), 0, ground_.rows() - 2);
  const double fx = std::clamp(gx - cx, 0.0, 1.0), fy = std::clamp(gy - cy, 0.0, 1.0);
  const auto at = [&](int c, int rr) { return ground_.clearance({c, rr}); };
  const double top = at(cx, cy) * (1 - fx) + at(cx + 1, cy) * fx;
  const double bottom = at(cx, cy + 1) * (1 - fx) + at(cx + 1, cy + 1) * fx;
  return static_cast<float>(top * (1 - fy) + bottom * fy);
}

CamVidClass SceneShader::label(const SceneHit& hit) const {
  const int building =
      hit.surface == Surface::kWall ? walls_[static_cast<std::size_t>(hit.object)].building : -1;
  return class_of(hit.surface, building);
}

cv::Vec3f SceneShader::shade(const SceneHit& hit, const Eigen::Vector3d& origin, const Eigen::Vector3f& d,
                             float angular_footprint, const Lighting& light) const {
  if (hit.surface == Surface::kSky) return sky_radiance(light, d, angular_footprint);
  const Eigen::Vector3f o = origin.cast<float>();
  const Eigen::Vector3f p = o + hit.t * d;
  // The footprint grows as the surface turns away from the ray (grazing ground, walls seen obliquely).
  const auto footprint_for = [&](const Eigen::Vector3f& n) {
    return hit.t * angular_footprint / std::max(std::abs(n.dot(d)), 0.05f);
  };
  cv::Vec3f radiance;
  switch (hit.surface) {
    case Surface::kWall: {
      const auto i = static_cast<std::size_t>(hit.object);
      const WorldWall& w = walls_[i];
      const Eigen::Vector2f e = (w.segment.b - w.segment.a).cast<float>().normalized();
      Eigen::Vector3f n(e.y(), -e.x(), 0);
      if (n.dot(d) > 0) n = -n;  // the side facing the camera
      const float length = wall_length_[i];
      radiance = lit(facade_albedo(wall_style_[i], hit.along * length, p.z(), length, footprint_for(n)), n,
                     1.0f, light);
      break;
    }
    case Surface::kGround: {
      const Eigen::Vector3f n(0, 0, 1);
      radiance = lit(ground_albedo(p.x(), p.y(), clearance(p.x(), p.y()), footprint_for(n), ground_seed_), n,
                     1.0f, light);
      break;
    }
    case Surface::kCrown: {
      const auto i = static_cast<std::size_t>(hit.object);
      const Tree& t = trees_[i];
      const Eigen::Vector3f rel(p.x() - static_cast<float>(t.position.x()),
                                p.y() - static_cast<float>(t.position.y()),
                                p.z() - static_cast<float>(t.crown_centre_z));
      const auto r2 = static_cast<float>(t.crown_radius * t.crown_radius);
      const auto h2 = static_cast<float>(t.crown_half_height * t.crown_half_height);
      const Eigen::Vector3f n = Eigen::Vector3f(rel.x() / r2, rel.y() / r2, rel.z() / h2).normalized();
      float shade = 1;
      const cv::Vec3f albedo = crown_albedo(tree_style_[i], rel, footprint_for(n), shade);
      // Foliage is lit through: a gap sees less sun as well as less sky.
      radiance = lit(albedo, n, shade, light) * (0.5f + 0.5f * shade);
      break;
    }
    case Surface::kTrunk: {
      const auto i = static_cast<std::size_t>(hit.object);
      const Tree& t = trees_[i];
      const Eigen::Vector2f rel(p.x() - static_cast<float>(t.position.x()),
                                p.y() - static_cast<float>(t.position.y()));
      const Eigen::Vector3f n = Eigen::Vector3f(rel.x(), rel.y(), 0).normalized();
      const float around = std::atan2(rel.y(), rel.x()) * static_cast<float>(t.trunk_radius);
      // Under the crown the trunk is in its shade.
      radiance = lit(trunk_albedo(tree_style_[i], around, p.z(), footprint_for(n)), n, 0.8f, light) * 0.6f;
      break;
    }
    default:
      break;
  }
  const float haze = 1.0f - std::exp(-hit.t / kHazeDistance);
  return radiance * (1.0f - haze) + light.sky_horizon * haze;
}

}  // namespace lineloc::sim

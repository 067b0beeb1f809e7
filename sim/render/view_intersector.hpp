// First-hit queries for every pixel of one camera placement, faster than sim/world/ray_caster for whole
// images: walls and trees are sorted once into azimuth bins around the camera centre (an angular
// rasterisation of the 2.5D world), each bin's candidates ordered by their nearest horizontal distance.
// A pixel tests only its bin's candidates, and stops at the first candidate farther than its best hit or
// one no later candidate can reach at the pixel's elevation (walls and crowns end at a known height), so
// sky pixels end early too. Intersections are exact (the bins only choose candidates), so the two
// cameras of a pair see the same geometry to float precision.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/world/ray_caster.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim {

struct SceneHit {
  Surface surface = Surface::kSky;
  float t = 0;      // metres along the unit direction
  int object = -1;  // index into walls (walls) or trees (trunks, crowns)
  float along = 0;  // walls: the hit's position along the wall as a fraction from segment.a
};

// The azimuths, radians, that the pixels of a camera look along: [lo, lo + span]. span >= 2 pi = all.
struct AzimuthRange {
  double lo = 0;
  double span = 0;
};

class ViewIntersector {
 public:
  // `origin`: camera centre, world frame. Candidates farther than max_range (horizontally) are dropped:
  // a ray that meets nothing nearer is sky (or ground).
  ViewIntersector(const std::vector<WorldWall>& walls, const std::vector<Tree>& trees,
                  const Eigen::Vector3d& origin, const AzimuthRange& range, double max_range);

  // `d`: unit direction in the world frame, with its azimuth inside the range given at construction.
  SceneHit intersect(const Eigen::Vector3f& d) const;

  std::size_t candidates() const { return entries_.size(); }  // for statistics and tests

 private:
  struct Entry {
    float near = 0;       // horizontal distance from the camera to the object's nearest part
    float max_slope = 0;  // the steepest elevation slope (dz / horizontal) at which any of this and the
                          // following entries of the bin can still be hit
    std::uint32_t id = 0;
  };
  static constexpr std::uint32_t kTreeBit = 0x80000000u;

  int bin_of(float azimuth) const;
  void add(double start, double span, const Entry& entry, std::vector<std::pair<int, Entry>>& out) const;
  void test_wall(std::uint32_t i, const Eigen::Vector3f& d, SceneHit& best) const;
  void test_tree(std::uint32_t i, const Eigen::Vector3f& d, SceneHit& best) const;

  struct LocalWall {  // relative to the camera centre
    Eigen::Vector2f a, e;
    float height;
  };
  struct LocalTree {
    Eigen::Vector2f centre;
    float trunk_radius, trunk_height, crown_radius, crown_scale, crown_z;
  };
  std::vector<LocalWall> walls_;
  std::vector<LocalTree> trees_;
  float z0_ = 0;
  double lo_ = 0;
  double bin_width_ = 0;
  int bins_ = 0;
  std::vector<std::uint32_t> bin_start_;  // CSR: bin b holds entries_[bin_start_[b], bin_start_[b + 1])
  std::vector<Entry> entries_;
};

// The azimuth range of a camera with these pixel rays (camera frame) and this orientation (world from
// camera), from its image border, widened by `margin` radians; all around when the zenith or nadir is in
// view.
AzimuthRange azimuth_range(const std::vector<Eigen::Vector3f>& border_rays, const Eigen::Matrix3f& rotation,
                           double margin);

}  // namespace lineloc::sim

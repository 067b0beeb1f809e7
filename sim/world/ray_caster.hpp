// Casts 3D rays through the 2.5D world: ground plane z = 0, vertical walls from the ground to their height
// (a ray above a wall's top where it crosses it passes over, on to farther and taller walls), tree trunks
// (vertical cylinders) and crowns (ellipsoids). Nothing above: a ray that meets nothing is sky.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/world/world.hpp"

namespace lineloc::sim {

enum class Surface : std::uint8_t { kSky, kGround, kWall, kTrunk, kCrown };

struct WorldHit {
  Surface surface = Surface::kSky;
  double range = 0;  // along the unit direction, metres
  int object = -1;   // building index (walls; -1 for free walls), tree index (trunks, crowns)
};

class RayCaster {
 public:
  // `cell` is the side of the acceleration grid's square cells, metres.
  explicit RayCaster(const World& world, double cell = 4.0);

  // `direction` must have unit length. Hits farther than max_range are sky.
  WorldHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const;

 private:
  struct Candidate {
    double t;
    WorldHit hit;
  };
  void test_wall(std::uint32_t index, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                 Candidate& best) const;
  void test_tree(std::uint32_t index, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                 Candidate& best) const;
  const std::vector<std::uint32_t>* cell(long ix, long iy) const;

  static constexpr std::uint32_t kTreeBit = 0x80000000u;

  std::vector<WorldWall> walls_;
  std::vector<Tree> trees_;
  Vec2 corner_;  // world position of cell (0, 0)'s corner
  double cell_;
  long cols_ = 0;
  long rows_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;  // walls by index, trees by index | kTreeBit
};

}  // namespace lineloc::sim

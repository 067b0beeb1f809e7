#include "sim/scan/scan_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/block_map.hpp"
#include "tests/unit/support/geometry_checks.hpp"

namespace lineloc::sim {
namespace {

using ::lineloc::testing::distance_to_segment;

struct Scene {
  World world;
  Pose2 pose{52.5, 42.5, 0.7};  // the street crossing between the first four blocks
  Scene() { world = *build_world(make_block_map({}), {}, 8); }
};

ScanOptions noiseless() {
  ScanOptions o;
  o.stereo.sigma_d = 0;
  o.stereo.dropout = 0;
  o.stereo.outlier_rate = 0;
  return o;
}

Eigen::Vector3d to_world(const Pose2& pose, const ScanPoint& p) {
  const Vec2 xy = pose.apply(Vec2(p.x, p.y));
  return {xy.x(), xy.y(), p.z};
}

// Residual of a point from the surface it claims to lie on (metres, or the ellipsoid's level - 1).
double surface_residual(const World& w, const Eigen::Vector3d& p, Surface s, int object) {
  const Vec2 xy(p.x(), p.y());
  switch (s) {
    case Surface::kGround:
      return std::abs(p.z());
    case Surface::kWall: {
      double best = 1e9;
      for (const WorldWall& wall : w.walls()) {
        if (wall.building != object) continue;
        if (p.z() < -1e-6 || p.z() > wall.height + 1e-6) continue;
        best = std::min(best, distance_to_segment(xy, wall.segment));
      }
      return best;
    }
    case Surface::kTrunk: {
      const Tree& t = w.trees[static_cast<std::size_t>(object)];
      return std::abs((xy - t.position).norm() - t.trunk_radius) +
             (p.z() > t.trunk_height + 1e-6 ? 1.0 : 0.0);
    }
    case Surface::kCrown: {
      const Tree& t = w.trees[static_cast<std::size_t>(object)];
      const double e = (xy - t.position).squaredNorm() / (t.crown_radius * t.crown_radius) +
                       std::pow((p.z() - t.crown_centre_z) / t.crown_half_height, 2);
      return std::abs(e - 1.0);
    }
    case Surface::kSky:
      break;
  }
  return 1e9;
}

TEST(SimScan, NoiselessPointsLieOnTheSurfacesTheyHit) {
  const Scene scene;
  const RayCaster caster(scene.world);
  const ClassifierModel classifier({}, scene.world.trees.size(), 1);
  Rng noise = make_stream(1, "n"), labels = make_stream(1, "l");
  const auto points = simulate_scan(caster, scene.pose, noiseless(), classifier, noise, labels);
  ASSERT_GT(points.size(), 5000u);
  int counts[5] = {0, 0, 0, 0, 0};
  for (const SimulatedPoint& sp : points) {
    ASSERT_NE(sp.truth, Surface::kSky);  // no outliers asked for
    const Eigen::Vector3d p = to_world(scene.pose, sp.point);
    // Float storage (PLY): ~1e-5 m at tens of metres.
    ASSERT_LT(surface_residual(scene.world, p, sp.truth, sp.object), 1e-4) << static_cast<int>(sp.truth);
    ASSERT_LE((p - Eigen::Vector3d(scene.pose.x, scene.pose.y, 1.2)).norm(), 40.0 / 0.77);
    ++counts[static_cast<int>(sp.truth)];
  }
  EXPECT_GT(counts[static_cast<int>(Surface::kWall)], 2000);
  EXPECT_GT(counts[static_cast<int>(Surface::kGround)], 200);
  EXPECT_GT(counts[static_cast<int>(Surface::kTrunk)] + counts[static_cast<int>(Surface::kCrown)], 50);
}

TEST(SimScan, StereoNoiseGrowsWithTheSquareOfDepth) {
  const Scene scene;
  const RayCaster caster(scene.world);
  const ClassifierModel classifier({}, scene.world.trees.size(), 1);
  ScanOptions o = noiseless();
  o.stereo.sigma_d = 0.25;
  Rng noise = make_stream(2, "n"), labels = make_stream(2, "l");
  const auto points = simulate_scan(caster, scene.pose, o, classifier, noise, labels);
  // Ground points: the noise moves them along their ray, so z leaves 0 in proportion to the range error.
  // Normalize each wall point's offset by the model's sigma_Z = Z^2 sigma_d / (f B), taken horizontally.
  int within = 0, total = 0, noticeable = 0;
  for (const SimulatedPoint& sp : points) {
    if (sp.truth != Surface::kWall) continue;
    const Eigen::Vector3d p = to_world(scene.pose, sp.point);
    const double range = (p - Eigen::Vector3d(scene.pose.x, scene.pose.y, 1.2)).norm();
    const double sigma = range * range * 0.25 / (983.0 * 0.24);  // depth ~ range: an upper bound per ray
    const double residual = surface_residual(scene.world, p, sp.truth, sp.object);
    if (residual > 1e8) continue;  // pushed over the wall's top by the noise
    ++total;
    within += residual <= 4 * sigma;
    noticeable += residual > 0.05 * sigma;
  }
  ASSERT_GT(total, 1000);
  EXPECT_GT(within, 0.99 * total);
  EXPECT_GT(noticeable, 0.5 * total);  // there is noise
}

TEST(SimScan, ClassifierSeparatesBuildingsFromGroundAndErrsOnTrees) {
  const Scene scene;
  const RayCaster caster(scene.world);
  for (const double tree_error : {0.0, 1.0}) {
    ClassifierOptions co;
    co.tree_error = tree_error;
    const ClassifierModel classifier(co, scene.world.trees.size(), 1);
    Rng noise = make_stream(3, "n"), labels = make_stream(3, "l");
    const auto points = simulate_scan(caster, scene.pose, noiseless(), classifier, noise, labels);
    double sum[5] = {0, 0, 0, 0, 0};
    int n[5] = {0, 0, 0, 0, 0};
    for (const SimulatedPoint& sp : points) {
      ASSERT_GE(sp.point.building, 0.0f);
      ASSERT_LE(sp.point.building, 1.0f);
      const int k = static_cast<int>(sp.truth == Surface::kTrunk ? Surface::kCrown : sp.truth);
      sum[k] += sp.point.building;
      ++n[k];
    }
    const auto mean = [&](Surface s) { return sum[static_cast<int>(s)] / n[static_cast<int>(s)]; };
    EXPECT_GT(mean(Surface::kWall), 0.7);
    EXPECT_LT(mean(Surface::kGround), 0.25);
    if (tree_error == 0.0) {
      EXPECT_LT(mean(Surface::kCrown), 0.25);
    } else {
      EXPECT_GT(mean(Surface::kCrown), 0.75);
    }
  }
}

TEST(SimScan, GeometryDoesNotDependOnTheClassifier) {
  const Scene scene;
  const RayCaster caster(scene.world);
  ClassifierOptions other;
  other.tree_error = 0.9;
  other.building_miss_rate = 0.5;
  const ClassifierModel a({}, scene.world.trees.size(), 1), b(other, scene.world.trees.size(), 99);
  Rng na = make_stream(4, "n"), la = make_stream(4, "l"), nb = make_stream(4, "n"), lb = make_stream(5, "l");
  const auto pa = simulate_scan(caster, scene.pose, {}, a, na, la);
  const auto pb = simulate_scan(caster, scene.pose, {}, b, nb, lb);
  ASSERT_EQ(pa.size(), pb.size());
  int differing_labels = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa[i].point.x, pb[i].point.x);
    ASSERT_EQ(pa[i].point.z, pb[i].point.z);
    differing_labels += pa[i].point.building != pb[i].point.building;
  }
  EXPECT_GT(differing_labels, static_cast<int>(pa.size() / 2));
}

TEST(SimScan, OutliersAndDropoutsAtTheirRates) {
  const Scene scene;
  const RayCaster caster(scene.world);
  const ClassifierModel classifier({}, scene.world.trees.size(), 1);
  Rng n1 = make_stream(6, "n"), l1 = make_stream(6, "l"), n2 = make_stream(6, "n"), l2 = make_stream(6, "l");
  ScanOptions clean = noiseless();
  ScanOptions dirty = clean;
  dirty.stereo.dropout = 0.2;
  dirty.stereo.outlier_rate = 0.05;
  const auto a = simulate_scan(caster, scene.pose, clean, classifier, n1, l1);
  const auto b = simulate_scan(caster, scene.pose, dirty, classifier, n2, l2);
  int outliers = 0;
  for (const SimulatedPoint& sp : b) outliers += sp.truth == Surface::kSky;
  // Outlier disparities are drawn inside the searched range, so every outlier ray gives a point.
  EXPECT_NEAR(outliers / 20100.0, 0.05, 0.01);
  const double kept = static_cast<double>(b.size() - outliers) / static_cast<double>(a.size());
  EXPECT_NEAR(kept, 0.8 * 0.95, 0.03);
}

}  // namespace
}  // namespace lineloc::sim

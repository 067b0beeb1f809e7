#include "sim/map_errors/map_errors.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/block_map.hpp"

namespace lineloc::sim {
namespace {

TEST(SimMapErrors, ShiftsAndRotationsAreBoundedAndRigid) {
  BlockMapSpec spec;
  spec.blocks_x = 8;
  spec.blocks_y = 8;
  spec.height = 12;
  const LineMap truth = make_block_map(spec);
  MapErrorOptions o;
  o.missing_fraction = 0;
  o.badly_drawn_fraction = 1;  // every building takes the large error, so the bounds are exercised
  Rng rng = make_stream(1, "map_errors");
  MapErrorReport report;
  const LineMap map = perturb_map(truth, o, rng, &report);
  ASSERT_EQ(map.polygons.size(), truth.polygons.size());
  double largest_shift = 0, largest_rotation = 0;
  for (std::size_t i = 0; i < truth.polygons.size(); ++i) {
    const auto& a = truth.polygons[i].points;
    const auto& b = map.polygons[i].points;
    EXPECT_EQ(map.polygons[i].id, truth.polygons[i].id);
    EXPECT_EQ(map.polygons[i].height, truth.polygons[i].height);
    const Vec2 centroid = ring_centroid(a);
    EXPECT_NEAR(
        (centroid - Vec2(spec.street_width + (i % 8) * 45.0 + 15, spec.street_width + (i / 8) * 35.0 + 10))
            .norm(),
        0, 1e-9);
    const double rot_bound = deg2rad(o.max_rotation_deg);
    for (std::size_t k = 0; k < a.size(); ++k) {
      // Vertex moves: at most the shift plus the rotation's arc at that vertex's distance from the centroid.
      const double moved = (b[k] - a[k]).norm();
      EXPECT_LE(moved, o.max_shift + rot_bound * (a[k] - centroid).norm() + 1e-9);
      // Rigid: edges keep their lengths.
      const std::size_t n = (k + 1) % a.size();
      EXPECT_NEAR((b[n] - b[k]).norm(), (a[n] - a[k]).norm(), 1e-9);
    }
    largest_shift = std::max(largest_shift, (ring_centroid(b) - centroid).norm());
    largest_rotation = std::max(largest_rotation, std::abs(report.polygons[i].rotation));
  }
  // Uses most of its range over 64 buildings (and so is not accidentally zero).
  EXPECT_GT(largest_shift, 0.8 * o.max_shift);
  EXPECT_LE(largest_shift, o.max_shift + 1e-9);
  EXPECT_GT(largest_rotation, deg2rad(0.8 * o.max_rotation_deg));
}

TEST(SimMapErrors, MostBuildingsAreDrawnWellAndSomeBadly) {
  BlockMapSpec spec;
  spec.blocks_x = 20;
  spec.blocks_y = 20;
  const LineMap truth = make_block_map(spec);
  MapErrorOptions o;
  o.missing_fraction = 0;
  o.badly_drawn_fraction = 0.15;
  Rng rng = make_stream(4, "map_errors");
  MapErrorReport report;
  perturb_map(truth, o, rng, &report);
  int bad = 0;
  double good_sq = 0, bad_sq = 0;
  for (const FeatureError& f : report.polygons) {
    EXPECT_LE(f.shift.norm(), o.max_shift + 1e-9);
    if (f.badly_drawn) {
      ++bad;
      bad_sq += f.shift.squaredNorm();
    } else {
      good_sq += f.shift.squaredNorm();
    }
  }
  const int n = static_cast<int>(report.polygons.size());
  ASSERT_EQ(n, 400);
  // 15% of 400 = 60, binomial sd ~7.
  EXPECT_GT(bad, 35);
  EXPECT_LT(bad, 85);
  // Well drawn: RMS shift sqrt(2) * 0.2 m; badly drawn: uniform over the 2 m disc, RMS 2 / sqrt(2) m.
  EXPECT_NEAR(std::sqrt(good_sq / (n - bad)), std::sqrt(2.0) * o.drawing_sigma, 0.05);
  EXPECT_NEAR(std::sqrt(bad_sq / bad), o.max_shift / std::sqrt(2.0), 0.25);
}

TEST(SimMapErrors, ExactlyTheRequestedFractionIsMissing) {
  BlockMapSpec spec;
  spec.blocks_x = 10;
  spec.blocks_y = 6;
  const LineMap truth = make_block_map(spec);
  MapErrorOptions o;
  o.missing_fraction = 0.05;
  Rng rng = make_stream(2, "map_errors");
  MapErrorReport report;
  const LineMap map = perturb_map(truth, o, rng, &report);
  EXPECT_EQ(map.polygons.size(), 57u);  // 60 - round(3.0)
  int flagged = 0;
  for (const FeatureError& f : report.polygons) flagged += f.missing;
  EXPECT_EQ(flagged, 3);
  EXPECT_EQ(map.segments.size(), 4u);  // 5% of 4 rounds to none
}

TEST(SimMapErrors, ZeroErrorsGiveTheSameMap) {
  const LineMap truth = make_block_map({});
  MapErrorOptions o;
  o.drawing_sigma = 0;
  o.drawing_rotation_deg = 0;
  o.max_shift = 0;
  o.max_rotation_deg = 0;
  o.missing_fraction = 0;
  Rng rng = make_stream(3, "map_errors");
  const LineMap map = perturb_map(truth, o, rng);
  ASSERT_EQ(map.polygons.size(), truth.polygons.size());
  for (std::size_t i = 0; i < truth.polygons.size(); ++i) {
    for (std::size_t k = 0; k < truth.polygons[i].points.size(); ++k) {
      EXPECT_NEAR((map.polygons[i].points[k] - truth.polygons[i].points[k]).norm(), 0, 1e-12);
    }
  }
  ASSERT_EQ(map.segments.size(), truth.segments.size());
}

}  // namespace
}  // namespace lineloc::sim

// The branch-and-bound search must return exactly what scoring every pose returns: the same candidates in
// the same order with the same scores, on maps and scans it was not tuned on.
#include <gtest/gtest.h>

#include <random>

#include "core/likelihood/distance_field.hpp"
#include "core/likelihood/field_likelihood.hpp"
#include "core/mcl/global_search.hpp"
#include "tests/unit/mcl/synthetic_world.hpp"

namespace lineloc {
namespace {

// Random buildings (rectangles and triangles, some touching or overlapping) in a square of `size` metres.
LineMap random_map(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> at(0.0, size), extent(3.0, 20.0), angle(0.0, 2 * M_PI);
  std::uniform_int_distribution<int> count(3, 25);
  LineMap map;
  const int n = count(rng);
  for (int b = 0; b < n; ++b) {
    const Vec2 c(at(rng), at(rng));
    const double w = extent(rng), h = extent(rng), t = angle(rng);
    const Vec2 u(std::cos(t), std::sin(t)), v(-std::sin(t), std::cos(t));
    MapPolygon poly;
    poly.height = 10.0;
    if (b % 4 == 3) {
      poly.points = {c, c + w * u, c + h * v};
    } else {
      poly.points = {c, c + w * u, c + w * u + h * v, c + h * v};
    }
    map.polygons.push_back(poly);
  }
  return map;
}

// Wall points seen from `pose` plus clutter anywhere around it, with random building weights, in the
// robot frame.
OmniScan random_scan(std::mt19937_64& rng, const LineMap& map, const Pose2& pose) {
  OmniScan scan = testing::ideal_scan(map, pose, 30.0, 0.5);
  std::uniform_real_distribution<double> u(-25.0, 25.0), prob(0.0, 1.0);
  for (int k = 0; k < 60; ++k) {
    scan.points.push_back(
        {static_cast<float>(u(rng)), static_cast<float>(u(rng)), 2.0f, static_cast<float>(prob(rng))});
  }
  for (ScanPoint& p : scan.points) {
    if (p.z > 0.5f) p.building = std::min(p.building, static_cast<float>(0.2 + 0.8 * prob(rng)));
  }
  return scan;
}

void expect_same(const std::vector<Candidate>& got, const std::vector<Candidate>& want,
                 const std::string& where) {
  ASSERT_EQ(got.size(), want.size()) << where;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].score, want[i].score) << where << " rank " << i;
    ASSERT_EQ(got[i].pose.x, want[i].pose.x) << where << " rank " << i;
    ASSERT_EQ(got[i].pose.y, want[i].pose.y) << where << " rank " << i;
    ASSERT_EQ(got[i].pose.theta, want[i].pose.theta) << where << " rank " << i;
  }
}

TEST(GlobalSearch, BranchAndBoundReturnsExactlyWhatTheExhaustiveSearchReturns) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const OpenCvExecutor parallel(1);
  for (int trial = 0; trial < 24; ++trial) {
    const LineMap map = random_map(rng, 50.0 + 60.0 * unit(rng));
    DistanceFieldOptions fo;
    // Small margins too: then a point beyond the field may stand for an unsaturated cell.
    fo.margin = trial % 3 == 0 ? 2.0 : 45.0;
    fo.resolution = trial % 2 == 0 ? 0.2 : 0.25;
    auto field = DistanceField::build(map, fo);
    ASSERT_TRUE(field.ok()) << field.error().message;
    FieldLikelihoodOptions lo;
    lo.see_through_penalty = trial % 4 == 0 ? 0.0 : 1.0;  // with and without free cells
    lo.floor = 0.01 + 0.2 * unit(rng);
    const FieldLikelihood lik(*field, lo);
    const Box2& box = field->map_extent();
    const Pose2 truth{box.min.x() + unit(rng) * box.size().x(), box.min.y() + unit(rng) * box.size().y(),
                      2 * M_PI * unit(rng) - M_PI};
    const ScanSamples samples = make_scan_samples(random_scan(rng, map, truth), ScanSampleOptions{});
    if (samples.samples.empty()) continue;
    GlobalSearchOptions o;
    o.position_step = std::vector<double>{0.5, 1.0, 2.0, 3.0}[trial % 4];
    o.heading_step_deg = std::vector<double>{5.0, 10.0, 30.0}[trial % 3];
    o.sigma = 0.5 + 2.0 * unit(rng);
    o.top_k = std::vector<int>{1, 7, 200, 3000}[(trial / 4) % 4];
    const PreparedScan prepared = lik.prepare(search_samples(samples, o.max_samples), o.sigma);
    SearchRegion region{box, std::nullopt, 0};
    if (trial % 5 == 1)
      region = SearchRegion{Box2{truth.translation().array() - 15.0, truth.translation().array() + 15.0},
                            truth.translation(), 15.0};
    const std::string where = "trial " + std::to_string(trial);
    const std::vector<Candidate> want = global_search_exhaustive(lik, prepared, region, o, parallel);
    expect_same(global_search(lik, prepared, region, o, serial_executor()), want, where + " serial");
    expect_same(global_search(lik, prepared, region, o, parallel), want, where + " parallel");
  }
}

}  // namespace
}  // namespace lineloc

#include "core/map/segment_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace lineloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Segment> random_segments(std::mt19937& rng, int n, double extent, double max_length) {
  std::uniform_real_distribution<double> pos(0, extent), len(0.1, max_length), ang(-M_PI, M_PI);
  std::vector<Segment> out;
  for (int i = 0; i < n; ++i) {
    const Vec2 a(pos(rng), pos(rng));
    const double l = len(rng), t = ang(rng);
    out.push_back({a, a + l * Vec2(std::cos(t), std::sin(t))});
  }
  return out;
}

// Reference tests, written differently from the index's own.
bool segments_intersect(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) {
  const double den = (q.x() - p.x()) * (s.y() - r.y()) - (q.y() - p.y()) * (s.x() - r.x());
  if (den == 0) return false;
  const double u = ((r.x() - p.x()) * (s.y() - r.y()) - (r.y() - p.y()) * (s.x() - r.x())) / den;
  const double v = ((r.x() - p.x()) * (q.y() - p.y()) - (r.y() - p.y()) * (q.x() - p.x())) / den;
  return u >= 0 && u <= 1 && v >= 0 && v <= 1;
}

bool brute_meets_box(const Segment& s, const Box2& box) {
  if (box.contains(s.a) || box.contains(s.b)) return true;
  const Vec2 c[4] = {box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}};
  for (int i = 0; i < 4; ++i)
    if (segments_intersect(s.a, s.b, c[i], c[(i + 1) % 4])) return true;
  return false;
}

double brute_distance(const Segment& s, const Vec2& p) {
  double best = std::min((p - s.a).norm(), (p - s.b).norm());
  const Vec2 e = (s.b - s.a).normalized();
  const double along = (p - s.a).dot(e);
  if (along > 0 && along < s.length())
    best = std::min(best, std::abs(e.x() * (p - s.a).y() - e.y() * (p - s.a).x()));
  return best;
}

double brute_ray(const std::vector<Segment>& segs, const Vec2& o, const Vec2& d, double max_range) {
  double best = kInf;
  for (const Segment& s : segs) {
    const Vec2 e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (den == 0) continue;
    const double t = ((s.a.x() - o.x()) * e.y() - (s.a.y() - o.y()) * e.x()) / den;
    const double u = ((s.a.x() - o.x()) * d.y() - (s.a.y() - o.y()) * d.x()) / den;
    if (t >= 0 && t <= max_range && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

SegmentIndex build_ok(std::vector<Segment> segs, SegmentIndexOptions options = {}) {
  Result<SegmentIndex> index = SegmentIndex::build(std::move(segs), options);
  EXPECT_TRUE(index.ok()) << (index.ok() ? "" : index.error().message);
  return std::move(index).value();
}

TEST(SegmentIndex, RejectsNonFiniteCoordinatesAndBadCellSize) {
  const Result<SegmentIndex> nan = SegmentIndex::build({{{0, 0}, {1, 1}}, {{0, std::nan("")}, {1, 1}}});
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("segment 1"), std::string::npos) << nan.error().message;
  EXPECT_FALSE(SegmentIndex::build({{{0, 0}, {1, 1}}}, {.cell_size = 0}).ok());
  EXPECT_FALSE(SegmentIndex::build({{{0, 0}, {1, 1}}}, {.cell_size = kInf}).ok());
}

TEST(SegmentIndex, EmptyIndexAnswersNothing) {
  const SegmentIndex index = build_ok({});
  std::vector<std::uint32_t> ids{7};
  index.ids_near({0, 0}, 100, ids);
  EXPECT_TRUE(ids.empty());
  EXPECT_FALSE(index.first_hit({0, 0}, {1, 0}, 100).has_value());
  EXPECT_EQ(SegmentIndex().size(), 0u);
}

TEST(SegmentIndex, BoxAndDiscQueriesMatchBruteForceOnRandomMaps) {
  std::mt19937 rng(11);
  std::vector<std::uint32_t> ids;
  std::vector<IndexedSegment> segs_out;
  for (int map = 0; map < 20; ++map) {
    const std::vector<Segment> segs = random_segments(rng, 300, 200, map % 2 ? 5 : 60);
    const SegmentIndex index = build_ok(segs, {.cell_size = map % 3 == 0 ? 3.0 : 8.0});
    std::uniform_real_distribution<double> pos(-20, 220), size(0, 40);
    for (int q = 0; q < 30; ++q) {
      Box2 box;
      box.extend(Vec2(pos(rng), pos(rng)));
      box.extend(Vec2(box.min.x() + size(rng), box.min.y() + size(rng)));
      index.ids_in_box(box, ids);
      std::vector<std::uint32_t> expected;
      for (std::uint32_t i = 0; i < segs.size(); ++i)
        if (brute_meets_box(segs[i], box)) expected.push_back(i);
      std::sort(ids.begin(), ids.end());
      ASSERT_EQ(ids, expected) << "map " << map << " box query " << q;
      index.segments_in_box(box, segs_out);
      ASSERT_EQ(segs_out.size(), expected.size());
      for (const IndexedSegment& s : segs_out) EXPECT_EQ(s.segment.a, segs[s.id].a);

      const Vec2 p(pos(rng), pos(rng));
      const double r = size(rng);
      index.ids_near(p, r, ids);
      expected.clear();
      for (std::uint32_t i = 0; i < segs.size(); ++i)
        if (brute_distance(segs[i], p) <= r) expected.push_back(i);
      std::sort(ids.begin(), ids.end());
      ASSERT_EQ(ids, expected) << "map " << map << " disc query " << q;
      index.segments_near(p, r, segs_out);
      EXPECT_EQ(segs_out.size(), expected.size());
    }
  }
}

TEST(SegmentIndex, FirstHitMatchesBruteForce) {
  std::mt19937 rng(5);
  int hits = 0;
  for (int map = 0; map < 20; ++map) {
    const std::vector<Segment> segs = random_segments(rng, 200, 150, 20);
    const SegmentIndex index = build_ok(segs);
    std::uniform_real_distribution<double> pos(-30, 180), ang(-M_PI, M_PI), range(0, 120);
    for (int q = 0; q < 200; ++q) {
      const Vec2 o(pos(rng), pos(rng));
      const double t = ang(rng), max_range = range(rng);
      const Vec2 d(std::cos(t), std::sin(t));
      const double expected = brute_ray(segs, o, d, max_range);
      const std::optional<RayHit> hit = index.first_hit(o, 3.0 * d, max_range);  // direction need not be unit
      ASSERT_EQ(hit.has_value(), expected < kInf) << "map " << map << " ray " << q;
      if (!hit) continue;
      ++hits;
      EXPECT_NEAR(hit->distance, expected, 1e-9);
      EXPECT_NEAR((hit->point - (o + expected * d)).norm(), 0, 1e-9);
      EXPECT_NEAR(brute_distance(segs[hit->id], hit->point), 0, 1e-9);
    }
  }
  EXPECT_GT(hits, 500);  // the comparison exercised hits, not only misses
}

TEST(SegmentIndex, FirstHitEdgeCases) {
  const SegmentIndex index = build_ok({{{0, 0}, {10, 0}}, {{20, -1}, {20, 1}}});
  // Along a segment: hits its nearer end; from inside it: distance 0.
  std::optional<RayHit> hit = index.first_hit({-5, 0}, {1, 0}, 100);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 0u);
  EXPECT_DOUBLE_EQ(hit->distance, 5);
  hit = index.first_hit({4, 0}, {1, 0}, 100);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->distance, 0);
  hit = index.first_hit({15, 0}, {1, 0}, 100);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 1u);
  EXPECT_DOUBLE_EQ(hit->distance, 5);
  EXPECT_FALSE(index.first_hit({15, 0}, {1, 0}, 4.9));
  EXPECT_FALSE(index.first_hit({15, 0}, {0, 0}, 100));
  EXPECT_FALSE(index.first_hit({15, 0}, {std::nan(""), 0}, 100));
  // From far outside the grid.
  hit = index.first_hit({-1000, 0.5}, {1, 0}, kInf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, 1u);
  EXPECT_DOUBLE_EQ(hit->distance, 1020);
}

TEST(SegmentIndex, RecordsProperCrossingsOnlyWithASharedPoint) {
  // 0 and 1 cross; 2 ends on 0 (T-junction); 3 shares an endpoint with 0; 4 overlaps 0 collinearly.
  const SegmentIndex index = build_ok(
      {{{0, 0}, {10, 0}}, {{5, -5}, {5, 5}}, {{7, 0}, {7, 3}}, {{10, 0}, {12, 4}}, {{8, 0}, {14, 0}}});
  ASSERT_EQ(index.crossings(0).size(), 1u);
  ASSERT_EQ(index.crossings(1).size(), 1u);
  EXPECT_EQ(index.crossings(0)[0].other, 1u);
  EXPECT_DOUBLE_EQ(index.crossings(0)[0].t, 0.5);
  EXPECT_DOUBLE_EQ(index.crossings(1)[0].t, 0.5);
  EXPECT_EQ(index.crossings(0)[0].point, index.crossings(1)[0].point);
  EXPECT_TRUE(index.crossings(2).empty());
  EXPECT_TRUE(index.crossings(3).empty());
  EXPECT_TRUE(index.crossings(4).empty());
}

TEST(SegmentIndex, CrossingsMatchBruteForceAndAreSorted) {
  std::mt19937 rng(3);
  const std::vector<Segment> segs = random_segments(rng, 400, 100, 30);
  const SegmentIndex index = build_ok(segs, {.cell_size = 4});
  for (std::uint32_t i = 0; i < segs.size(); ++i) {
    std::vector<std::uint32_t> expected, got;
    for (std::uint32_t j = 0; j < segs.size(); ++j)
      if (j != i && properly_cross(segs[i], segs[j])) expected.push_back(j);
    double last_t = 0;
    for (const WallCrossing& c : index.crossings(i)) {
      got.push_back(c.other);
      EXPECT_GE(c.t, last_t);
      last_t = c.t;
      EXPECT_NEAR(brute_distance(segs[i], c.point), 0, 1e-9);
      EXPECT_NEAR(brute_distance(segs[c.other], c.point), 0, 1e-9);
    }
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected) << "segment " << i;
  }
}

TEST(SegmentIndex, FarFlungMapKeepsTheGridBounded) {
  // 2000 km apart at 8 m cells would need 6e10 cells; the index grows the cell instead.
  const SegmentIndex index =
      build_ok({{{0, 0}, {1, 0}}, {{2e6, 2e6}, {2e6 + 1, 2e6}}}, {.max_cells = 1 << 16});
  EXPECT_LT(index.memory_bytes(), 1u << 20);
  EXPECT_GT(index.cell_size(), 8.0);
  std::vector<std::uint32_t> ids;
  index.ids_near({2e6, 2e6}, 1, ids);
  EXPECT_EQ(ids, std::vector<std::uint32_t>{1});
}

TEST(SegmentIndex, QueriesOutsideTheMapFindNothing) {
  const SegmentIndex index = build_ok({{{0, 0}, {10, 10}}});
  std::vector<std::uint32_t> ids;
  index.ids_near({100, 100}, 5, ids);
  EXPECT_TRUE(ids.empty());
  Box2 box;
  box.extend(Vec2(20, -5));
  box.extend(Vec2(30, 5));
  index.ids_in_box(box, ids);
  EXPECT_TRUE(ids.empty());
  index.ids_in_box(Box2{}, ids);  // an empty box
  EXPECT_TRUE(ids.empty());
  index.ids_near({5, 0}, -1, ids);
  EXPECT_TRUE(ids.empty());
}

TEST(SegmentIndex, SteadyStateQueriesReuseTheOutputBuffer) {
  std::mt19937 rng(8);
  const SegmentIndex index = build_ok(random_segments(rng, 2000, 300, 10));
  std::vector<std::uint32_t> ids;
  index.ids_near({150, 150}, 60, ids);  // the largest query first: the buffer grows once
  ASSERT_GT(ids.size(), 100u);
  const std::uint32_t* data = ids.data();
  const std::size_t capacity = ids.capacity();
  for (int i = 0; i < 100; ++i) {
    index.ids_near({100.0 + i, 120.0}, 40, ids);
    ASSERT_EQ(ids.data(), data);
    ASSERT_EQ(ids.capacity(), capacity);
  }
}

}  // namespace
}  // namespace lineloc

#include "core/visibility/visibility_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "core/map/map_import.hpp"
#include "core/map/map_yaml.hpp"

namespace lineloc {
namespace {

constexpr double kRange = 40.0;

struct TestMap {
  std::vector<Segment> walls;
  std::vector<std::vector<Vec2>> rings;  // building outlines, for "not inside a building"
};

void add_rectangle(TestMap& map, const Vec2& lo, const Vec2& hi) {
  const std::vector<Vec2> ring{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (std::size_t i = 0; i < 4; ++i) map.walls.push_back({ring[i], ring[(i + 1) % 4]});
  map.rings.push_back(ring);
}

// City blocks 55 m square on a 70 m pitch; each block is split into terraced houses (shared walls), some
// set back from the street, some left out (yards), so shadows and gaps vary.
TestMap random_city(std::uint32_t seed, int blocks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  TestMap map;
  for (int bx = 0; bx < blocks; ++bx) {
    for (int by = 0; by < blocks; ++by) {
      const Vec2 corner(70.0 * bx, 70.0 * by);
      const int houses = 2 + static_cast<int>(rng() % 4);
      for (int row = 0; row < 2; ++row) {
        for (int h = 0; h < houses; ++h) {
          if (unit(rng) < 0.15) continue;  // a yard
          Vec2 lo = corner + Vec2(55.0 * h / houses, 27.5 * row);
          Vec2 hi = corner + Vec2(55.0 * (h + 1) / houses, 27.5 * (row + 1));
          if (unit(rng) < 0.3)
            (row == 0 ? lo.y() : hi.y()) += (row == 0 ? 1 : -1) * 3 * unit(rng);  // set back
          add_rectangle(map, lo, hi);
        }
      }
    }
  }
  return map;
}

bool inside(const std::vector<Vec2>& ring, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

std::vector<Vec2> street_points(const TestMap& map, int n, std::uint32_t seed) {
  Box2 box;
  for (const Segment& s : map.walls) {
    box.extend(s.a);
    box.extend(s.b);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
  std::vector<Vec2> out;
  while (static_cast<int>(out.size()) < n) {
    const Vec2 p(ux(rng), uy(rng));
    bool in_building = false;
    for (const auto& ring : map.rings) in_building = in_building || inside(ring, p);
    if (!in_building) out.push_back(p);
  }
  return out;
}

struct Interval {
  double lo, hi;
};
using PerWall = std::map<std::uint32_t, std::vector<Interval>>;

PerWall by_wall(const std::vector<VisiblePiece>& pieces) {
  PerWall out;
  for (const VisiblePiece& p : pieces) out[p.segment].push_back({p.t0, p.t1});
  return out;
}

// Parameter range of wall s within distance r of p (empty: lo >= hi).
Interval in_disc(const Segment& s, const Vec2& p, double r) {
  const Vec2 e = s.b - s.a, a = s.a - p;
  const double qa = e.squaredNorm(), qb = a.dot(e), qc = a.squaredNorm() - r * r;
  const double disc = qb * qb - qa * qc;
  if (disc <= 0) return {1, 0};
  const double sq = std::sqrt(disc);
  return {std::max(0.0, (-qb - sq) / qa), std::min(1.0, (-qb + sq) / qa)};
}

double overlap(const Interval& a, const Interval& b) {
  return std::max(0.0, std::min(a.hi, b.hi) - std::max(a.lo, b.lo));
}

// Metres of `a` not covered by `b` (each a set of disjoint intervals per wall), optionally only inside
// `clip`.
double uncovered(const std::vector<Segment>& walls, const PerWall& a, const PerWall& b,
                 const Vec2* centre = nullptr) {
  double metres = 0;
  for (const auto& [wall, intervals] : a) {
    const Interval clip = centre ? in_disc(walls[wall], *centre, kRange) : Interval{0, 1};
    const auto other = b.find(wall);
    for (const Interval& i : intervals) {
      double len = overlap(i, clip);
      if (other != b.end())
        for (const Interval& j : other->second)
          len -= overlap({std::max(i.lo, clip.lo), std::min(i.hi, clip.hi)}, j);
      metres += std::max(0.0, len) * walls[wall].length();
    }
  }
  return metres;
}

struct CacheError {
  double exact = 0, missed = 0, added = 0, added_in_range = 0;
  std::uint64_t bypasses = 0;
};

CacheError measure(const TestMap& map, int queries, std::uint32_t seed) {
  const SegmentIndex index = SegmentIndex::build(map.walls).value();
  VisibilityCache cache = VisibilityCache::create(index, kRange, {.cell_size = 0.5}).value();
  VisibilityWorkspace workspace;
  std::vector<VisiblePiece> exact;
  CacheError err;
  const PerWall none;
  for (const Vec2& p : street_points(map, queries, seed)) {
    visible_segments(index, map.walls, p, kRange, workspace, exact);
    const PerWall e = by_wall(exact), c = by_wall(cache.visible_from(p));
    err.exact += uncovered(map.walls, e, none);
    err.missed += uncovered(map.walls, e, c);
    err.added += uncovered(map.walls, c, e);
    err.added_in_range += uncovered(map.walls, c, e, &p);
  }
  err.bypasses = cache.stats().bypasses;
  std::printf(
      "cache error over %d queries: exact %.0f m visible, missed %.3f%%, added %.3f%% (%.3f%% within range), "
      "%llu bypasses\n",
      queries, err.exact, 100 * err.missed / err.exact, 100 * err.added / err.exact,
      100 * err.added_in_range / err.exact, static_cast<unsigned long long>(err.bypasses));
  return err;
}

// The bounds stated in visibility_cache.hpp.
void expect_within_stated_bounds(const CacheError& err) {
  ASSERT_GT(err.exact, 0);
  EXPECT_LT(err.missed / err.exact, 0.005);
  EXPECT_LT(err.added / err.exact, 0.03);
  EXPECT_LT(err.added_in_range / err.exact, 0.005);
}

TEST(VisibilityCache, ErrorOnASyntheticCityIsWithinTheStatedBound) {
  expect_within_stated_bounds(measure(random_city(7, 6), 400, 1));
}

TEST(VisibilityCache, ErrorOnTheCampusMapIsWithinTheStatedBound) {
  // The shipped map, or the OSM file it is imported from while it is not there yet.
  const std::filesystem::path yaml = std::filesystem::path(LINELOC_CONFIG_DIR) / "maps" / "campus.yaml";
  const std::filesystem::path osm =
      std::filesystem::path(LINELOC_SHARED_DATA) / "osm" / "unmsm_campus_lima.osm";
  Result<LineMap> loaded = Error{"unread"};
  if (std::filesystem::exists(yaml)) {
    loaded = load_map(yaml);
  } else {
    if (!std::filesystem::exists(osm))
      GTEST_SKIP() << "neither " << yaml << " nor the shared campus OSM file";
    Result<ImportedMap> imported = import_map(osm);
    ASSERT_TRUE(imported.ok()) << imported.error().message;
    loaded = std::move(imported->map);
  }
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  TestMap map;
  map.walls = loaded->walls();
  for (const MapPolygon& polygon : loaded->polygons) map.rings.push_back(polygon.points);
  expect_within_stated_bounds(measure(map, 400, 2));
}

TEST(VisibilityCache, AnswersWithTheCellCentresInflatedView) {
  const TestMap map = random_city(3, 2);
  const SegmentIndex index = SegmentIndex::build(map.walls).value();
  VisibilityCache cache = VisibilityCache::create(index, kRange, {.cell_size = 1.0}).value();
  EXPECT_DOUBLE_EQ(cache.lookup_range(), kRange + std::sqrt(0.5));
  VisibilityWorkspace workspace;
  std::vector<VisiblePiece> expected;
  const Vec2 p(62.3, 30.8);  // in a street; centre (62.5, 30.5)
  visible_segments(index, map.walls, {62.5, 30.5}, cache.lookup_range(), workspace, expected);
  const std::vector<VisiblePiece>& got = cache.visible_from(p);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].segment, expected[i].segment);
    EXPECT_EQ(got[i].t0, expected[i].t0);
    EXPECT_EQ(got[i].t1, expected[i].t1);
  }
  EXPECT_EQ(cache.stats().misses, 1u);
  cache.visible_from({62.9, 30.1});  // same cell
  EXPECT_EQ(cache.stats().hits, 1u);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(VisibilityCache, QueryAcrossAWallFromItsCellCentreIsExact) {
  // The wall x = 10.2 cuts cell [10, 10.5) x [0, 0.5): the centre (10.25, 0.25) is on the far side.
  const std::vector<Segment> walls{{{10.2, -5}, {10.2, 5}}, {{20, -5}, {20, 5}}, {{0, -5}, {0, 5}}};
  const SegmentIndex index = SegmentIndex::build(walls).value();
  VisibilityCache cache = VisibilityCache::create(index, kRange, {.cell_size = 0.5}).value();
  const std::vector<VisiblePiece>& got = cache.visible_from({10.1, 0.25});
  EXPECT_EQ(cache.stats().bypasses, 1u);
  EXPECT_EQ(cache.size(), 0u);
  ASSERT_EQ(got.size(), 2u);  // x = 10.2 and x = 0, never x = 20 behind the wall
  EXPECT_EQ(got[0].segment, 0u);
  EXPECT_EQ(got[1].segment, 2u);
}

TEST(VisibilityCache, EvictsLeastRecentlyUsedAndStaysBounded) {
  const TestMap map = random_city(5, 3);
  const SegmentIndex index = SegmentIndex::build(map.walls).value();
  VisibilityCache cache =
      VisibilityCache::create(index, kRange, {.cell_size = 0.5, .max_entries = 8}).value();
  // Street points along y = 62 (between block rows), one per cell.
  auto point = [](int i) { return Vec2(0.25 + 0.5 * i, 62.25); };
  std::size_t largest = 0;
  for (int i = 0; i < 100; ++i) largest = std::max(largest, cache.visible_from(point(i)).size());
  EXPECT_EQ(cache.size(), 8u);
  EXPECT_EQ(cache.stats().misses, 100u);
  EXPECT_EQ(cache.stats().evictions, 92u);
  EXPECT_EQ(cache.stats().hits, 0u);

  cache.visible_from(point(92));  // the oldest kept entry: a hit, and now the newest
  EXPECT_EQ(cache.stats().hits, 1u);
  cache.visible_from(point(200));  // evicts 93, the least recently used, not 92
  cache.visible_from(point(92));
  EXPECT_EQ(cache.stats().hits, 2u);
  cache.visible_from(point(93));
  EXPECT_EQ(cache.stats().misses, 102u);

  std::size_t peak = 0;
  for (int i = 0; i < 2000; ++i) {  // many more cells than entries
    largest = std::max(largest, cache.visible_from(point(i % 400)).size());
    peak = std::max(peak, cache.memory_bytes());
  }
  EXPECT_EQ(cache.size(), 8u);
  // 8 entries, each at most twice the largest visible set (vector growth), plus the fixed tables.
  EXPECT_LT(peak, 8 * (2 * largest * sizeof(VisiblePiece) + 128) + 2 * largest * sizeof(VisiblePiece) + 4096);
  cache.clear();
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.stats().misses, 0u);
}

TEST(VisibilityCache, RejectsBadOptions) {
  const SegmentIndex index;
  EXPECT_FALSE(VisibilityCache::create(index, 0).ok());
  EXPECT_FALSE(VisibilityCache::create(index, 40, {.cell_size = -1}).ok());
  EXPECT_FALSE(VisibilityCache::create(index, 40, {.max_entries = 0}).ok());
  VisibilityCache cache = VisibilityCache::create(index, 40).value();
  EXPECT_TRUE(cache.visible_from({std::nan(""), 0}).empty());
  EXPECT_TRUE(cache.visible_from({1, 1}).empty());
}

}  // namespace
}  // namespace lineloc

// visible_segments against a brute-force reference on thousands of random maps.
//
// The reference samples points along every wall and tests each sightline against every other wall,
// straight from the definition in visibility.hpp. Where the two disagree, the sample is excused only if
// the reference's own verdict flips when the sample moves 1e-6 m along its wall: the verdict is
// discontinuous exactly at shadow edges, crossings and sightlines grazing an endpoint, so there it depends
// on the last bit of rounding (of the sample point, and of the piece boundaries the sweep computes). Such
// points carry no length. Every other sample must agree exactly, and the total visible length must match
// the reference's midpoint-rule estimate within its discretisation bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "core/visibility/visibility.hpp"

namespace lineloc {
namespace {

constexpr int kSamplesPerWall = 16;
constexpr double kNudge = 1e-6;  // metres along the wall for the stability check

struct Xy {
  double x, y;
};
struct PlainWall {
  Xy a, b;
  bool radial;  // from the viewpoint: hides nothing, shows nothing
};

// Does the open sightline (v, p) meet wall u? The open segment excludes p, so a wall through p (one
// collinear with p's wall, or crossing it at p) does not hide p; "through p" allows 1e-10 m for the
// rounding of p itself. Walls meeting p's wall at a very shallow angle a few nanometres in front of p do
// hide it, so the allowance is kept that small.
bool sightline_blocked(Xy v, Xy p, const PlainWall& u) {
  const double sx = u.b.x - u.a.x, sy = u.b.y - u.a.y;
  const double len2 = sx * sx + sy * sy;
  const double along = std::clamp(((p.x - u.a.x) * sx + (p.y - u.a.y) * sy) / len2, 0.0, 1.0);
  if (std::hypot(u.a.x + along * sx - p.x, u.a.y + along * sy - p.y) <= 1e-10) return false;
  const double rx = p.x - v.x, ry = p.y - v.y;
  const double den = rx * sy - ry * sx;
  if (den == 0) return false;  // parallel: collinear would make u radial
  const double wx = u.a.x - v.x, wy = u.a.y - v.y;
  const double along_sight = (wx * sy - wy * sx) / den;
  const double along_wall = (wx * ry - wy * rx) / den;
  return along_sight > 0 && along_sight < 1 && along_wall >= 0 && along_wall <= 1;
}

bool reference_visible(const std::vector<PlainWall>& walls, std::size_t w, double t, Xy v, double range) {
  const PlainWall& wall = walls[w];
  if (wall.radial) return false;
  const Xy p{wall.a.x + t * (wall.b.x - wall.a.x), wall.a.y + t * (wall.b.y - wall.a.y)};
  if (std::hypot(p.x - v.x, p.y - v.y) > range) return false;
  for (std::size_t u = 0; u < walls.size(); ++u)
    if (u != w && !walls[u].radial && sightline_blocked(v, p, walls[u])) return false;
  return true;
}

bool algorithm_visible(const std::vector<VisiblePiece>& pieces, std::uint32_t w, double t) {
  for (const VisiblePiece& p : pieces)
    if (p.segment == w && p.t0 <= t && t <= p.t1) return true;
  return false;
}

struct Tally {
  long samples = 0;
  long visible = 0;
  long excused = 0;
  int queries = 0;
};

std::string describe_case(const std::vector<Segment>& walls, const Vec2& v, double range) {
  std::ostringstream os;
  os.precision(17);
  os << "viewpoint (" << v.x() << ", " << v.y() << ") range " << range << " walls:";
  for (const Segment& s : walls)
    os << " [" << s.a.x() << "," << s.a.y() << " " << s.b.x() << "," << s.b.y() << "]";
  return os.str();
}

// Checks output invariants, every sample, and the total length for one query.
void check_query(const std::vector<Segment>& walls, const Vec2& v, double range, Tally& tally) {
  // The index's cell size sets which walls a query reads and in what order they reach the horizon, so it
  // takes turns: from cells much smaller than a wall to cells holding most of the map.
  constexpr double kCellSizes[] = {4.0, 0.7, 2.5, 12.0};
  const double cell_size = kCellSizes[tally.queries % 4];
  const Result<SegmentIndex> index = SegmentIndex::build(walls, {.cell_size = cell_size});
  ASSERT_TRUE(index.ok());
  static VisibilityWorkspace workspace;  // reused across maps, as callers do
  static std::vector<VisiblePiece> pieces;
  visible_segments(*index, walls, v, range, workspace, pieces);
  ++tally.queries;

  std::vector<PlainWall> plain;
  for (const Segment& s : walls) plain.push_back({{s.a.x(), s.a.y()}, {s.b.x(), s.b.y()}, is_radial(s, v)});
  const Xy pv{v.x(), v.y()};

  std::vector<int> pieces_per_wall(walls.size(), 0);
  double algorithm_length = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const VisiblePiece& p = pieces[i];
    ASSERT_LT(p.segment, walls.size());
    ASSERT_TRUE(0 <= p.t0 && p.t0 < p.t1 && p.t1 <= 1)
        << describe_case(walls, v, range) << " cell " << cell_size;
    if (i > 0) {
      ASSERT_LE(pieces[i - 1].segment, p.segment);
      if (pieces[i - 1].segment == p.segment) {
        ASSERT_GT(p.t0, pieces[i - 1].t1);  // merged
      }
    }
    ASSERT_LE((p.a - v).norm(), range * (1 + 1e-12) + 1e-12);
    ASSERT_LE((p.b - v).norm(), range * (1 + 1e-12) + 1e-12);
    ++pieces_per_wall[p.segment];
    algorithm_length += p.length();
  }

  double reference_length = 0, length_bound = 1e-9;
  for (std::uint32_t w = 0; w < walls.size(); ++w) {
    const double len = walls[w].length();
    int seen = 0;
    for (int k = 0; k < kSamplesPerWall; ++k) {
      const double t = (k + 0.5) / kSamplesPerWall;
      const bool expected = reference_visible(plain, w, t, pv, range);
      const bool got = algorithm_visible(pieces, w, t);
      ++tally.samples;
      seen += expected;
      tally.visible += expected;
      if (expected == got) continue;
      const double dt = kNudge / len;
      const bool stable = reference_visible(plain, w, t - dt, pv, range) == expected &&
                          reference_visible(plain, w, t + dt, pv, range) == expected;
      ASSERT_FALSE(stable) << "wall " << w << " t " << t << " reference says " << expected << "; "
                           << describe_case(walls, v, range) << " cell " << cell_size;
      ++tally.excused;
    }
    reference_length += len * seen / kSamplesPerWall;
    // Midpoint rule: only cells holding a boundary of the visible set err, by at most one cell each.
    length_bound += 2.0 * std::max(1, pieces_per_wall[w]) * len / kSamplesPerWall;
  }
  ASSERT_NEAR(algorithm_length, reference_length, length_bound)
      << describe_case(walls, v, range) << " cell " << cell_size;
}

Vec2 lattice(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> c(0, n);
  return {double(c(rng)), double(c(rng))};
}

// Integer endpoints on a small lattice: collinear overlaps, duplicates, shared endpoints, T-junctions
// and crossings at exact points, all exactly representable.
std::vector<Segment> lattice_map(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(4, 22), kind(0, 9);
  std::vector<Segment> walls;
  const int n = count(rng);
  while (static_cast<int>(walls.size()) < n) {
    const int k = kind(rng);
    if (k == 0 && !walls.empty()) {  // a copy or a reversed copy of an existing wall
      const Segment s = walls[rng() % walls.size()];
      walls.push_back(rng() % 2 ? s : Segment{s.b, s.a});
      continue;
    }
    if (k == 1 && !walls.empty()) {  // continue from an existing endpoint
      const Segment& s = walls[rng() % walls.size()];
      walls.push_back({rng() % 2 ? s.a : s.b, lattice(rng, 8)});
      if (walls.back().length() == 0) walls.pop_back();
      continue;
    }
    Segment s{lattice(rng, 8), lattice(rng, 8)};
    if (k < 6)
      s.b.y() = s.a.y();  // many horizontal/vertical walls: collinear with each other
    else if (k < 8)
      s.b.x() = s.a.x();
    if (s.length() > 0) walls.push_back(s);
  }
  return walls;
}

std::vector<Segment> random_segment_map(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(3, 30);
  std::uniform_real_distribution<double> pos(0, 20), len(0.5, 15), ang(-M_PI, M_PI);
  std::vector<Segment> walls;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    const Vec2 a(pos(rng), pos(rng));
    const double t = ang(rng);
    walls.push_back({a, a + len(rng) * Vec2(std::cos(t), std::sin(t))});
  }
  return walls;
}

void add_ring(std::vector<Segment>& walls, const std::vector<Vec2>& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) walls.push_back({ring[i], ring[(i + 1) % ring.size()]});
}

// Building-like rectangles (some rotated, some overlapping each other) on a 40 m square.
std::vector<Segment> building_map(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(1, 8);
  std::uniform_real_distribution<double> pos(0, 40), size(2, 12), unit(0, 1);
  std::vector<Segment> walls;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    const Vec2 c(pos(rng), pos(rng));
    const double w = size(rng), h = size(rng), t = unit(rng) < 0.5 ? 0.0 : unit(rng) * M_PI;
    const Vec2 ex = 0.5 * w * Vec2(std::cos(t), std::sin(t)), ey = 0.5 * h * Vec2(-std::sin(t), std::cos(t));
    add_ring(walls, {c - ex - ey, c + ex - ey, c + ex + ey, c - ex + ey});
  }
  return walls;
}

// Random star-shaped rings (simple polygons), possibly overlapping. Consecutive vertex angles differ by
// less than pi, so each ring's centre lies inside it; `inside` receives the first one's.
std::vector<Segment> ring_map(std::mt19937& rng, Vec2& inside) {
  std::uniform_int_distribution<int> rings(1, 4), points(4, 9);
  std::uniform_real_distribution<double> pos(0, 30), radius(1, 10), unit(0, 1);
  std::vector<Segment> walls;
  const int n = rings(rng);
  for (int i = 0; i < n; ++i) {
    const Vec2 c(pos(rng), pos(rng));
    if (i == 0) inside = c;
    std::vector<double> angles(points(rng));
    for (std::size_t k = 0; k < angles.size(); ++k)
      angles[k] = (k + 0.9 * unit(rng)) * 2 * M_PI / angles.size();
    std::vector<Vec2> ring;
    for (double a : angles) ring.push_back(c + radius(rng) * Vec2(std::cos(a), std::sin(a)));
    add_ring(walls, ring);
  }
  return walls;
}

// Terraced rows: rectangles sharing their side walls exactly (the same corner values, so the shared
// walls are exact reversed duplicates), each row rotated as a whole.
std::vector<Segment> terrace_map(std::mt19937& rng) {
  std::uniform_int_distribution<int> rows(1, 3), houses(2, 6);
  std::uniform_real_distribution<double> pos(0, 30), width(2, 7), depth(4, 10), unit(0, 1);
  std::vector<Segment> walls;
  const int n = rows(rng);
  for (int r = 0; r < n; ++r) {
    const Vec2 origin(pos(rng), pos(rng));
    const double angle = unit(rng) < 0.5 ? 0.0 : unit(rng) * M_PI, h = depth(rng);
    const Vec2 along(std::cos(angle), std::sin(angle)), across(-std::sin(angle), std::cos(angle));
    std::vector<Vec2> bottom{origin}, top{origin + h * across};
    const int k = houses(rng);
    double x = 0;
    for (int i = 0; i < k; ++i) {
      x += width(rng);
      bottom.push_back(origin + x * along);
      top.push_back(origin + x * along + h * across);
    }
    for (int i = 0; i < k; ++i) add_ring(walls, {bottom[i], bottom[i + 1], top[i + 1], top[i]});
  }
  return walls;
}

// Random walls plus walls starting at a computed point of another wall (T-junctions up to rounding) and
// walls through a computed crossing of two others (three walls nearly concurrent).
std::vector<Segment> junction_map(std::mt19937& rng) {
  std::vector<Segment> walls = random_segment_map(rng);
  std::uniform_real_distribution<double> unit(0, 1), len(1, 10), ang(-M_PI, M_PI);
  const std::size_t n = walls.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment s = walls[i];
    const double t = ang(rng);
    const Vec2 dir(std::cos(t), std::sin(t));
    if (unit(rng) < 0.4) {
      const Vec2 start = s.a + unit(rng) * (s.b - s.a);
      walls.push_back({start, start + len(rng) * dir});
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!properly_cross(walls[i], walls[j]) || unit(rng) > 0.3) continue;
      const Vec2 x = walls[i].a + crossing_param(walls[i], walls[j]) * (walls[i].b - walls[i].a);
      walls.push_back({x - len(rng) * dir, x + len(rng) * dir});
      break;
    }
  }
  return walls;
}

Box2 extent_of(const std::vector<Segment>& walls) {
  Box2 b;
  for (const Segment& s : walls) {
    b.extend(s.a);
    b.extend(s.b);
  }
  return b;
}

Vec2 random_point_in(std::mt19937& rng, const Box2& box) {
  std::uniform_real_distribution<double> u(0, 1);
  return box.min + Vec2(u(rng) * box.size().x(), u(rng) * box.size().y());
}

double random_range(std::mt19937& rng, double map_size) {
  std::uniform_real_distribution<double> u(0, 1);
  const double x = u(rng);
  return x < 0.2 ? 1e6 : 1 + x * map_size;  // often clipping, sometimes covering everything
}

void report(const char* family, const Tally& t) {
  std::printf("%s: %d queries, %ld samples, %ld visible, %ld excused (unstable)\n", family, t.queries,
              t.samples, t.visible, t.excused);
  // The comparison must have meant something: plenty visible and hidden, few excused.
  EXPECT_GT(t.visible, t.samples / 20);
  EXPECT_LT(t.visible, t.samples - t.samples / 20);
  EXPECT_LT(t.excused, t.samples / 200);
}

TEST(VisibilityProperty, LatticeMapsWithCollinearTouchingAndCrossingWalls) {
  std::mt19937 rng(1);
  Tally tally;
  for (int map = 0; map < 800 && !HasFatalFailure(); ++map) {
    const std::vector<Segment> walls = lattice_map(rng);
    const Segment& some = walls[rng() % walls.size()];
    const Vec2 views[] = {
        lattice(rng, 8),              // often exactly on walls and endpoints
        lattice(rng, 16) / 2.0,       // half-lattice points
        rng() % 2 ? some.a : some.b,  // exactly on an endpoint
        0.5 * (some.a + some.b),      // exactly on a wall's interior
        random_point_in(rng, extent_of(walls).inflated(1)),
    };
    for (const Vec2& v : views) check_query(walls, v, random_range(rng, 10), tally);
  }
  report("lattice", tally);
}

TEST(VisibilityProperty, RandomSegments) {
  std::mt19937 rng(2);
  Tally tally;
  for (int map = 0; map < 700 && !HasFatalFailure(); ++map) {
    const std::vector<Segment> walls = random_segment_map(rng);
    for (int q = 0; q < 2; ++q)
      check_query(walls, random_point_in(rng, extent_of(walls)), random_range(rng, 25), tally);
    const Segment& some = walls[rng() % walls.size()];
    check_query(walls, some.a + 0.3 * (some.b - some.a), random_range(rng, 25),
                tally);  // on a wall, up to rounding
  }
  report("random segments", tally);
}

TEST(VisibilityProperty, BuildingRectangles) {
  std::mt19937 rng(3);
  Tally tally;
  for (int map = 0; map < 500 && !HasFatalFailure(); ++map) {
    const std::vector<Segment> walls = building_map(rng);
    for (int q = 0; q < 2; ++q)  // inside or outside buildings, as it falls
      check_query(walls, random_point_in(rng, extent_of(walls).inflated(3)), random_range(rng, 40), tally);
    check_query(walls, walls[rng() % walls.size()].a, random_range(rng, 40), tally);  // on a corner
  }
  report("buildings", tally);
}

TEST(VisibilityProperty, RandomRingsWithViewpointsInsideAndOut) {
  std::mt19937 rng(4);
  Tally tally;
  for (int map = 0; map < 600 && !HasFatalFailure(); ++map) {
    Vec2 inside;
    const std::vector<Segment> walls = ring_map(rng, inside);
    check_query(walls, inside, random_range(rng, 30), tally);
    check_query(walls, random_point_in(rng, extent_of(walls)), random_range(rng, 30), tally);
  }
  report("rings", tally);
}

TEST(VisibilityProperty, TerracesWithSharedWallsAndViewpointsOnTheCut) {
  std::mt19937 rng(5);
  Tally tally;
  for (int map = 0; map < 400 && !HasFatalFailure(); ++map) {
    const std::vector<Segment> walls = terrace_map(rng);
    const Box2 box = extent_of(walls).inflated(5);
    const Vec2 corner = walls[rng() % walls.size()].a;
    check_query(walls, random_point_in(rng, box), random_range(rng, 40), tally);
    // Level with a corner: its walls' endpoints lie exactly on the -x direction, where angles wrap.
    check_query(walls,
                Vec2(corner.x() + 3 + 10 * std::uniform_real_distribution<double>(0, 1)(rng), corner.y()),
                random_range(rng, 40), tally);
    check_query(walls, corner, random_range(rng, 40), tally);
  }
  report("terraces", tally);
}

TEST(VisibilityProperty, JunctionsAndNearlyConcurrentCrossings) {
  std::mt19937 rng(6);
  Tally tally;
  for (int map = 0; map < 400 && !HasFatalFailure(); ++map) {
    const std::vector<Segment> walls = junction_map(rng);
    for (int q = 0; q < 3; ++q)
      check_query(walls, random_point_in(rng, extent_of(walls)), random_range(rng, 25), tally);
  }
  report("junctions", tally);
}

}  // namespace
}  // namespace lineloc

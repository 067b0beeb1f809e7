// A spatial index over the map's walls: a uniform grid in compressed (CSR) form, built once.
//
// Why a grid and not an R-tree: the queries that matter (visibility discs of ~40 m, short rays, small
// boxes) cover a handful of cells, and a grid answers them with no tree descent and no allocation. A
// segment is registered in every cell its bounding box touches; a box query visits only the cells the
// box covers and reports each segment once (in the lowest cell of the overlap of the segment's cell range
// and the query's), so a query costs its cells plus its candidates, not the map. The cell size is an
// option; it grows when the map's extent would need more than `max_cells` cells.
//
// The index also records, once at build time, where walls properly cross one another, because exact
// visibility must split walls there. Each crossing point is computed once and shared by every wall
// through it, so that all of them switch sides at the same computed angle.
//
// Queries are const and touch no shared mutable state: several threads may query one index at once.
// Outputs go into caller-provided vectors, cleared first, so steady-state queries do not allocate.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"

namespace lineloc {

struct SegmentIndexOptions {
  double cell_size = 8.0;                        // metres
  std::size_t max_cells = std::size_t{1} << 22;  // bounds the grid's memory on sparse, far-flung maps
};

struct IndexedSegment {
  std::uint32_t id;  // position in the vector the index was built from
  Segment segment;
  bool crossed;  // it properly crosses another segment: crossings(id) is not empty
};

struct RayHit {
  std::uint32_t id;
  double distance;  // metres from the ray origin
  Vec2 point;
};

// A proper crossing of wall `id` by wall `other` (interiors cross, neither endpoint on the other wall).
struct WallCrossing {
  double t;             // parameter along this wall: a + t (b - a), in (0, 1]
  std::uint32_t other;  // the crossing wall
  Vec2 point;           // the crossing point, bit-identical for every wall crossing there
};

// Twice the signed area of (l.a, l.b, p): > 0 when p is left of l.a -> l.b. Every orientation decision
// about walls (crossings here, occlusion order in visibility) goes through this one expression so that
// they agree bit for bit.
inline double side_of_line(const Segment& l, const Vec2& p) {
  return (l.b.x() - l.a.x()) * (p.y() - l.a.y()) - (l.b.y() - l.a.y()) * (p.x() - l.a.x());
}
inline int sign_of(double x) { return (x > 0) - (x < 0); }

// Squared distance from p to the nearest point of segment s (a degenerate segment is its point a).
inline double squared_distance(const Segment& s, const Vec2& p) {
  const Vec2 e = s.b - s.a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (s.a + t * e - p).squaredNorm();
}

// True when the interiors of u and w cross at a single point: each has its endpoints strictly on both
// sides of the other's line. Touching (a T-junction, a shared endpoint) and collinear overlap are not.
inline bool properly_cross(const Segment& u, const Segment& w) {
  return sign_of(side_of_line(w, u.a)) * sign_of(side_of_line(w, u.b)) < 0 &&
         sign_of(side_of_line(u, w.a)) * sign_of(side_of_line(u, w.b)) < 0;
}
// Where u meets w's line, as a parameter along u; meaningful when properly_cross(u, w).
inline double crossing_param(const Segment& u, const Segment& w) {
  const double sa = side_of_line(w, u.a);
  return sa / (sa - side_of_line(w, u.b));
}

class SegmentIndex {
 public:
  SegmentIndex() = default;  // an index of no segments

  // Fails when a coordinate is not finite (naming the segment), when cell_size is not a positive finite
  // number, or when there are more than 2^32 - 1 segments.
  static Result<SegmentIndex> build(std::vector<Segment> segments, const SegmentIndexOptions& options = {});

  std::size_t size() const { return segments_.size(); }
  const std::vector<Segment>& segments() const { return segments_; }
  const Segment& segment(std::uint32_t id) const { return segments_[id]; }
  double cell_size() const { return cell_size_; }
  std::size_t memory_bytes() const;

  // Segments that meet the closed box (exact test, not just bounding boxes). Order: unspecified but
  // deterministic. `out` is cleared first.
  void ids_in_box(const Box2& box, std::vector<std::uint32_t>& out) const;
  void segments_in_box(const Box2& box, std::vector<IndexedSegment>& out) const;

  // Segments whose distance to p is <= radius (exact point-segment distance).
  void ids_near(const Vec2& p, double radius, std::vector<std::uint32_t>& out) const;
  void segments_near(const Vec2& p, double radius, std::vector<IndexedSegment>& out) const;

  // The nearest point at distance in [0, max_range] along the ray origin + s * direction/|direction|
  // that lies on a segment (a ray running along a segment hits its nearer end). nullopt when nothing is
  // hit, or when direction is zero or not finite.
  std::optional<RayHit> first_hit(const Vec2& origin, const Vec2& direction, double max_range) const;

  // The proper crossings of segment `id` with other segments, sorted by t.
  std::span<const WallCrossing> crossings(std::uint32_t id) const {
    return {crossings_.data() + crossing_start_[id], crossings_.data() + crossing_start_[id + 1]};
  }

 private:
  struct CellRange {
    int x0, y0, x1, y1;  // inclusive
  };
  // A segment's registration in one cell. The geometry is inline so that a query reads its cells
  // sequentially instead of chasing ids across the whole map.
  struct CellEntry {
    Segment segment;
    std::uint32_t id;
    std::int32_t first_x, first_y;  // lowest cell of the segment's range: de-duplication without floats
    std::uint32_t crossed;          // 1 when crossings(id) is not empty (fills the padding)
  };
  int cell_x(double x) const;
  int cell_y(double y) const;
  CellRange cells_of(const Box2& box) const;
  // Calls f(entry) once for every segment registered in the cells `box` covers (a superset of the
  // segments meeting it; f does the exact test).
  template <typename F>
  void for_each_candidate(const Box2& box, F&& f) const;
  void find_crossings();

  std::vector<Segment> segments_;
  Vec2 origin_{0, 0};  // lower-left corner of cell (0, 0)
  double cell_size_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // nx * ny + 1 offsets into cells_
  std::vector<CellEntry> cells_;
  std::vector<std::uint32_t> crossing_start_{0};  // size() + 1 offsets into crossings_
  std::vector<WallCrossing> crossings_;
};

}  // namespace lineloc

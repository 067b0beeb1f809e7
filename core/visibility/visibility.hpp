// Exact 2D hidden-line removal: which parts of the map's walls a viewpoint sees within a range.
//
// Definition (what is implemented and tested): a point p on wall w is visible from v iff
//   |p - v| <= max_range, w is not radial from v (see is_radial), and the open segment (v, p) meets no
//   other non-radial wall.
// A radial wall (its line passes through v: walls through or ending at the viewpoint, and walls pointing
// straight at it) has zero angular width: it occludes nothing and is not visible. Walls that overlap
// collinearly are all visible where they overlap (none is strictly in front of the other).
//
// Method: the walls within range (SegmentIndex::segments_near) are clipped to the disc, split at their
// proper crossings (precomputed by the index) and at the -x direction where angles wrap, and swept by angle
// around v with events at piece endpoints and an ordered active set (front to back). Within two
// consecutive event angles no two active pieces cross, so the front piece is constant and visible there.
// Walls enter nearest first, and a piece that a coarse angular horizon already shows to lie behind nearer
// pieces is left out of the sweep (exactly: it could hide nothing visible either).
// Every occlusion decision is an orientation test on the original wall endpoints, never on computed
// points, so it is exact for exactly representable configurations (e.g. integer coordinates). Cost:
// O(n log n) in the n pieces within range; no allocation once the workspace has grown.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/types.hpp"
#include "core/map/segment_index.hpp"

namespace lineloc {

// A visible sub-segment [t0, t1] of wall `segment`: a = wall.a + t0 (wall.b - wall.a), b likewise with t1.
// Output pieces are sorted by (segment, t0); pieces of one wall never touch (adjacent ones are merged).
struct VisiblePiece {
  std::uint32_t segment;
  Vec2 a;
  Vec2 b;
  double t0;
  double t1;
  double length() const { return (b - a).norm(); }
};

// Walls seen at an angle below this sine (1e-12 rad: 4e-11 m of width at 40 m) count as radial, so that
// a viewpoint lying on a wall up to rounding treats it as passing through the viewpoint.
inline constexpr double kRadialSine = 1e-12;

inline bool is_radial(const Segment& wall, const Vec2& viewpoint) {
  const double s = side_of_line(wall, viewpoint);
  return s * s <=
         kRadialSine * kRadialSine * (wall.a - viewpoint).squaredNorm() * (wall.b - viewpoint).squaredNorm();
}

// Scratch memory reused between queries; one per thread. Move-only.
class VisibilityWorkspace {
 public:
  VisibilityWorkspace();
  ~VisibilityWorkspace();
  VisibilityWorkspace(VisibilityWorkspace&&) noexcept;
  VisibilityWorkspace& operator=(VisibilityWorkspace&&) noexcept;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// `walls` must be the vector `index` was built from (the sweep reads the index's own copy, laid out for
// the query; only the sizes are compared). Writes the visible pieces to `out` (cleared first).
// Nothing is visible when max_range is not positive, the viewpoint is not finite, or walls.size() differs
// from index.size().
void visible_segments(const SegmentIndex& index, const std::vector<Segment>& walls, const Vec2& viewpoint,
                      double max_range, VisibilityWorkspace& workspace, std::vector<VisiblePiece>& out);

// Convenience form returning a fresh vector (allocates the result).
std::vector<VisiblePiece> visible_segments(const SegmentIndex& index, const std::vector<Segment>& walls,
                                           const Vec2& viewpoint, double max_range,
                                           VisibilityWorkspace& workspace);

}  // namespace lineloc

// Internal to the visibility sweep (not a public API): the pieces it sweeps and the front-to-back order
// between two of them.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/geometry/types.hpp"
#include "core/map/segment_index.hpp"

namespace lineloc::sweep {

// A monotone stand-in for atan2(d.y, d.x) in (-2, 2] (the "diamond angle"): 2 is +-pi, and directions
// differing by pi differ by exactly 2. Cheaper than atan2, and exactly proportional vectors get exactly
// the same value, so events at one true angle (collinear endpoints) fall on one computed angle.
inline double pseudo_angle(const Vec2& d) {
  const double dy = d.y() + 0.0;  // turns -0 into +0 so that the -x direction is 2, never -2
  const double r = 1.0 - d.x() / (std::abs(d.x()) + std::abs(dy));
  return dy < 0 && r < 2.0 ? -r : r;  // a tiny negative dy can round to -2: that is the cut, +2
}
inline constexpr double kCutAngle = 2.0;  // pseudo_angle of the -x direction, where angles wrap

// A part of one wall, inside the range disc and between two consecutive crossings of the wall, spanning
// the angles from its start event to its end event counter-clockwise around the viewpoint.
struct Piece {
  const Segment* segment;  // the whole wall (the query's copy, so the sweep reads nothing map-wide)
  std::uint32_t wall;
  int view_side;          // sign_of(side_of_line(wall, viewpoint)); never 0 (radial walls make no pieces)
  double t_lo, t_hi;      // the part's parameter range along the wall, t_lo < t_hi
  double t_start, t_end;  // parameters at the start and end event
  Vec2 d_start, d_end;    // directions from the viewpoint to those points
  double mid() const { return 0.5 * (t_lo + t_hi); }
};

// A piece starts or ends at `angle`; at one angle, ends sort before starts.
struct Event {
  double angle;
  std::uint32_t piece;
  std::uint32_t is_start;  // 0 or 1
};

// A visible stretch [t_lo, t_hi] of a wall, before merging.
struct Stretch {
  const Segment* segment;
  std::uint32_t wall;
  double t_lo, t_hi;
};

// < 0 when p is nearer the viewpoint than q along every ray from it that meets both, > 0 when farther,
// 0 when they lie on one line. p and q must not cross inside their angular overlap, which holds because
// pieces are split at every proper crossing. Every test is an orientation of original wall endpoints.
inline int occlusion_order_ordered(const Piece& p, const Segment& pw, const Piece& q, const Segment& qw) {
  const int qa = sign_of(side_of_line(pw, qw.a)), qb = sign_of(side_of_line(pw, qw.b));
  const int pa = sign_of(side_of_line(qw, pw.a)), pb = sign_of(side_of_line(qw, pw.b));
  if (qa * qb < 0 && pa * pb < 0) {
    // The walls cross (the index split both there): p's piece lies on the side of q's line of the wall
    // end it shares a side of the crossing with. Same expression as the index, so the same t.
    const int p_side = p.mid() < crossing_param(pw, qw) ? pa : pb;
    return p_side == q.view_side ? -1 : 1;
  }
  if (qa * qb >= 0) {
    // q's wall lies on one closed side of p's line: it is nearer iff that is the viewer's side.
    if (qa == 0 && qb == 0) return 0;
    return (qa != 0 ? qa : qb) == p.view_side ? 1 : -1;
  }
  // Otherwise p's wall lies on one closed side of q's line (two walls that do not cross cannot both
  // straddle each other's line).
  return (pa != 0 ? pa : pb) == q.view_side ? -1 : 1;
}

// Antisymmetric by construction: the wall with the smaller id is always the subject, so rounding in
// near-degenerate cases cannot make both pieces "in front" of each other.
inline int occlusion_order(const Piece& p, const Segment& pw, const Piece& q, const Segment& qw) {
  if (p.wall == q.wall) return 0;
  return p.wall < q.wall ? occlusion_order_ordered(p, pw, q, qw) : -occlusion_order_ordered(q, qw, p, pw);
}

}  // namespace lineloc::sweep

#include "core/visibility/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <memory_resource>
#include <set>
#include <span>

#include "core/visibility/occlusion_horizon.hpp"
#include "core/visibility/sweep_pieces.hpp"

namespace lineloc {

using sweep::Event;
using sweep::Piece;
using sweep::Stretch;

struct VisibilityWorkspace::Impl {
  // Orders the active set front to back; ties (collinear pieces) by piece index, so the set is strict.
  struct FrontToBack {
    const Impl* ws;
    bool operator()(std::uint32_t x, std::uint32_t y) const {
      const int c = ws->order(x, y);
      return c != 0 ? c < 0 : x < y;
    }
  };
  using ActiveSet = std::pmr::set<std::uint32_t, FrontToBack>;

  // One end of a piece: the parameter along the wall, the direction from the viewpoint, its angle.
  struct Bound {
    double t;
    Vec2 dir;
    double angle;
    int turn;  // wraps past the -x direction since the wall's first bound, counter-clockwise
  };

  int order(std::uint32_t x, std::uint32_t y) const {
    const Piece &p = pieces[x], &q = pieces[y];
    return sweep::occlusion_order(p, *p.segment, q, *q.segment);
  }

  Vec2 viewpoint{0, 0};
  std::vector<IndexedSegment> near;  // walls within range, geometry copied out of the index
  std::vector<std::pair<double, std::uint32_t>> nearest_first;  // (squared distance, index into near)
  sweep::OcclusionHorizon horizon;
  std::vector<Bound> bounds;
  std::vector<Piece> pieces;
  std::vector<Event> events;
  std::vector<Stretch> stretches;
  // The pool keeps freed set nodes for the next query: no allocation once it has grown.
  std::pmr::unsynchronized_pool_resource pool;
  ActiveSet active{FrontToBack{this}, &pool};
  std::vector<ActiveSet::iterator> handles;
};

VisibilityWorkspace::VisibilityWorkspace() : impl_(std::make_unique<Impl>()) {}
VisibilityWorkspace::~VisibilityWorkspace() = default;
VisibilityWorkspace::VisibilityWorkspace(VisibilityWorkspace&&) noexcept = default;
VisibilityWorkspace& VisibilityWorkspace::operator=(VisibilityWorkspace&&) noexcept = default;

namespace {

using Impl = VisibilityWorkspace::Impl;

// The parameter range [c0, c1] of s inside the closed disc (v, r); false when it is empty or a point.
bool clip_to_disc(const Segment& s, const Vec2& v, double r, double& c0, double& c1) {
  const Vec2 a = s.a - v;
  const double r2 = r * r;
  const bool a_in = a.squaredNorm() <= r2;
  const bool b_in = (s.b - v).squaredNorm() <= r2;
  if (a_in && b_in) {
    c0 = 0;
    c1 = 1;
    return true;
  }
  // |a + t e|^2 = r^2, solved without cancellation.
  const Vec2 e = s.b - s.a;
  const double qa = e.squaredNorm(), qb = a.dot(e), qc = a.squaredNorm() - r2;
  const double disc = qb * qb - qa * qc;
  if (!(disc > 0) || qa == 0) return false;
  const double q = qb >= 0 ? -(qb + std::sqrt(disc)) : std::sqrt(disc) - qb;
  const double r1 = q / qa, r_2 = qc / q;
  c0 = a_in ? 0.0 : std::max(0.0, std::min(r1, r_2));
  c1 = b_in ? 1.0 : std::min(1.0, std::max(r1, r_2));
  return c0 < c1;
}

// The parameter along s's line where the ray from v in direction d meets it (inf/NaN when parallel).
double ray_param(const Segment& s, const Vec2& v, const Vec2& d) {
  return cross(s.a - v, d) / cross(d, s.b - s.a);
}

double clamp_param(double t, double lo, double hi) {
  if (!(t >= lo)) return lo;  // also NaN
  return t > hi ? hi : t;
}

double distance_at(const Segment& s, double t, const Vec2& v) { return (s.a + t * (s.b - s.a) - v).norm(); }

// Takes a piece into the sweep unless the horizon shows it hidden; then records what it hides.
void push_piece(Impl& w, const Piece& p, double start_angle, double end_angle) {
  if (!(start_angle < end_angle)) return;  // no width: it would end before it starts
  const Segment& s = *p.segment;
  const Vec2 e = s.b - s.a;
  const double nearest = std::clamp((w.viewpoint - s.a).dot(e) / e.squaredNorm(), p.t_lo, p.t_hi);
  if (w.horizon.hides(start_angle, end_angle, distance_at(s, nearest, w.viewpoint))) return;
  w.horizon.add(start_angle, end_angle,
                std::max(distance_at(s, p.t_lo, w.viewpoint), distance_at(s, p.t_hi, w.viewpoint)));
  const auto index = static_cast<std::uint32_t>(w.pieces.size());
  w.pieces.push_back(p);
  w.events.push_back({start_angle, index, 1});
  w.events.push_back({end_angle, index, 0});
}

// Clips wall `id` to the disc, splits it at its crossings and makes one piece per part, oriented
// counter-clockwise around the viewpoint; a part spanning the -x direction becomes two pieces.
void add_wall_pieces(Impl& w, const Segment& s, std::uint32_t id, std::span<const WallCrossing> crossings,
                     double range) {
  const Vec2& v = w.viewpoint;
  if (is_radial(s, v)) return;
  double c0 = 0, c1 = 1;
  if (!clip_to_disc(s, v, range, c0, c1)) return;
  const int view_side = sign_of(side_of_line(s, v));  // > 0: a -> b runs counter-clockwise
  const Vec2 e = s.b - s.a;
  w.bounds.clear();
  auto add_bound = [&](double t, const Vec2& point) {
    const Vec2 d = point - v;
    w.bounds.push_back({t, d, sweep::pseudo_angle(d), 0});
  };
  add_bound(c0, c0 == 0 ? s.a : Vec2(s.a + c0 * e));
  for (const WallCrossing& c : crossings)
    if (c.t > c0 && c.t < c1) add_bound(c.t, c.point);
  add_bound(c1, c1 == 1 ? s.b : Vec2(s.a + c1 * e));
  if (view_side < 0) std::reverse(w.bounds.begin(), w.bounds.end());

  // Counter-clockwise, the angles must not decrease: count a wrap past the -x direction as one more
  // turn, and let a bound that rounding put behind its predecessor take the predecessor's angle. Two
  // pieces of one wall then never overlap in angle (the order would treat them as one).
  for (std::size_t k = 1; k < w.bounds.size(); ++k) {
    Impl::Bound &prev = w.bounds[k - 1], &cur = w.bounds[k];
    cur.turn = prev.turn;
    if (cur.angle < prev.angle - 2.0) ++cur.turn;
    if (cur.turn == prev.turn && cur.angle < prev.angle) cur.angle = prev.angle;
  }

  for (std::size_t k = 0; k + 1 < w.bounds.size(); ++k) {
    const Impl::Bound &start = w.bounds[k], &end = w.bounds[k + 1];
    const double t_lo = std::min(start.t, end.t), t_hi = std::max(start.t, end.t);
    if (!(t_lo < t_hi)) continue;
    const Piece piece{&s, id, view_side, t_lo, t_hi, start.t, end.t, start.dir, end.dir};
    if (start.turn == end.turn) {
      // (A piece narrower than the angle's rounding hides nothing and shows nothing.)
      push_piece(w, piece, start.angle, end.angle);
      continue;
    }
    // Spans the -x direction: [start, cut] and [cut, end].
    const Vec2 cut(-1.0, 0.0);
    const double t_cut = clamp_param(ray_param(s, v, cut), t_lo, t_hi);
    Piece before = piece;
    before.t_end = t_cut;
    before.d_end = cut;
    push_piece(w, before, start.angle, sweep::kCutAngle);
    Piece after = piece;
    after.t_start = t_cut;
    after.d_start = cut;
    push_piece(w, after, -sweep::kCutAngle, end.angle);
  }
}

// The parameter of piece p's wall on the rays of the event group [gb, ge): exact when one of the events
// belongs to the same wall, otherwise where the group's first ray meets the wall.
double boundary_param(const Impl& w, const Piece& p, std::size_t gb, std::size_t ge) {
  for (std::size_t g = gb; g < ge; ++g) {
    const Event& e = w.events[g];
    const Piece& q = w.pieces[e.piece];
    if (q.wall == p.wall) return e.is_start ? q.t_start : q.t_end;
  }
  const Event& e = w.events[gb];
  const Piece& q = w.pieces[e.piece];
  const Vec2& d = e.is_start ? q.d_start : q.d_end;
  return clamp_param(ray_param(*p.segment, w.viewpoint, d), p.t_lo, p.t_hi);
}

void add_stretch(Impl& w, const Piece& p, double t_lo, double t_hi) {
  if (!(t_lo < t_hi)) return;
  if (!w.stretches.empty() && w.stretches.back().wall == p.wall) {
    Stretch& last = w.stretches.back();
    if (last.t_hi == t_lo) {
      last.t_hi = t_hi;
      return;
    }
    if (last.t_lo == t_hi) {
      last.t_lo = t_lo;
      return;
    }
  }
  w.stretches.push_back({p.segment, p.wall, t_lo, t_hi});
}

std::size_t group_end(const std::vector<Event>& events, std::size_t i) {
  std::size_t j = i;
  while (j < events.size() && events[j].angle == events[i].angle) ++j;
  return j;
}

// Between two consecutive event angles the front of the active set (and whatever lies on its line) is
// what the viewpoint sees.
void sweep_events(Impl& w) {
  std::vector<Event>& ev = w.events;
  std::sort(ev.begin(), ev.end(), [](const Event& l, const Event& r) {
    if (l.angle != r.angle) return l.angle < r.angle;
    if (l.is_start != r.is_start) return l.is_start < r.is_start;
    return l.piece < r.piece;
  });
  w.active.clear();
  w.handles.resize(w.pieces.size());
  std::size_t i = 0;
  while (i < ev.size()) {
    const std::size_t j = group_end(ev, i);
    for (std::size_t g = i; g < j; ++g) {
      if (ev[g].is_start)
        w.handles[ev[g].piece] = w.active.insert(ev[g].piece).first;
      else
        w.active.erase(w.handles[ev[g].piece]);
    }
    if (j == ev.size()) break;
    if (!w.active.empty()) {
      const std::size_t k = group_end(ev, j);
      const std::uint32_t front = *w.active.begin();
      for (auto it = w.active.begin(); it != w.active.end(); ++it) {
        if (it != w.active.begin() && w.order(front, *it) != 0) break;
        const Piece& p = w.pieces[*it];
        const double ta = boundary_param(w, p, i, j), tb = boundary_param(w, p, j, k);
        add_stretch(w, p, std::min(ta, tb), std::max(ta, tb));
      }
    }
    i = j;
  }
  w.active.clear();
}

void merge_stretches(Impl& w, std::vector<VisiblePiece>& out) {
  constexpr double kTouching = 1e-12;  // parameter gap below which two stretches are one
  std::sort(w.stretches.begin(), w.stretches.end(), [](const Stretch& l, const Stretch& r) {
    return l.wall != r.wall ? l.wall < r.wall : l.t_lo < r.t_lo;
  });
  const Segment* last = nullptr;
  for (const Stretch& s : w.stretches) {
    if (!out.empty() && out.back().segment == s.wall && s.t_lo <= out.back().t1 + kTouching) {
      out.back().t1 = std::max(out.back().t1, s.t_hi);
      continue;
    }
    if (last)
      out.back().b = out.back().t1 == 1 ? last->b : Vec2(last->a + out.back().t1 * (last->b - last->a));
    const Segment& seg = *s.segment;
    out.push_back(
        {s.wall, s.t_lo == 0 ? seg.a : Vec2(seg.a + s.t_lo * (seg.b - seg.a)), Vec2::Zero(), s.t_lo, s.t_hi});
    last = s.segment;
  }
  if (last) out.back().b = out.back().t1 == 1 ? last->b : Vec2(last->a + out.back().t1 * (last->b - last->a));
}

}  // namespace

void visible_segments(const SegmentIndex& index, const std::vector<Segment>& walls, const Vec2& viewpoint,
                      double max_range, VisibilityWorkspace& workspace, std::vector<VisiblePiece>& out) {
  out.clear();
  if (walls.size() != index.size() || !(max_range > 0) || !std::isfinite(viewpoint.x()) ||
      !std::isfinite(viewpoint.y()))
    return;
  Impl& w = workspace.impl();
  w.viewpoint = viewpoint;
  w.pieces.clear();
  w.events.clear();
  w.stretches.clear();
  index.segments_near(viewpoint, max_range, w.near);
  // Nearest walls first, so that the horizon drops the walls standing behind them.
  w.nearest_first.clear();
  for (std::uint32_t i = 0; i < w.near.size(); ++i) {
    const Segment& s = w.near[i].segment;
    const Vec2 e = s.b - s.a;
    const double len2 = e.squaredNorm();
    const double t = len2 > 0 ? std::clamp((viewpoint - s.a).dot(e) / len2, 0.0, 1.0) : 0.0;
    w.nearest_first.push_back({(s.a + t * e - viewpoint).squaredNorm(), i});
  }
  std::sort(w.nearest_first.begin(), w.nearest_first.end());
  w.horizon.reset();
  for (const auto& [unused, i] : w.nearest_first) {
    const IndexedSegment& s = w.near[i];
    const std::span<const WallCrossing> crossings =
        s.crossed ? index.crossings(s.id) : std::span<const WallCrossing>();
    add_wall_pieces(w, s.segment, s.id, crossings, max_range);
  }
  sweep_events(w);
  merge_stretches(w, out);
}

std::vector<VisiblePiece> visible_segments(const SegmentIndex& index, const std::vector<Segment>& walls,
                                           const Vec2& viewpoint, double max_range,
                                           VisibilityWorkspace& workspace) {
  std::vector<VisiblePiece> out;
  visible_segments(index, walls, viewpoint, max_range, workspace, out);
  return out;
}

}  // namespace lineloc

#include "core/map/segment_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace lineloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool boxes_overlap(const Box2& u, const Box2& w) {
  return u.min.x() <= w.max.x() && w.min.x() <= u.max.x() && u.min.y() <= w.max.y() && w.min.y() <= u.max.y();
}

Box2 box_of(const Segment& s) {
  Box2 b;
  b.extend(s.a);
  b.extend(s.b);
  return b;
}

// The segment meets the closed box; the bounding boxes are known to overlap. Then the only way to miss
// is for all four corners to lie strictly on one side of the segment's line.
bool segment_meets_box(const Segment& s, const Box2& box) {
  const int s0 = sign_of(side_of_line(s, box.min));
  const int s1 = sign_of(side_of_line(s, box.max));
  const int s2 = sign_of(side_of_line(s, Vec2(box.min.x(), box.max.y())));
  const int s3 = sign_of(side_of_line(s, Vec2(box.max.x(), box.min.y())));
  return !((s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0) || (s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0));
}

// Distance along the unit ray (o, d) to segment s within [0, max_range], or infinity.
double ray_distance(const Vec2& o, const Vec2& d, double max_range, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const Vec2 w = s.a - o;
  const double den = cross(d, e);
  if (den != 0) {
    const double t = cross(w, e) / den;
    const double u = cross(w, d) / den;
    return (t >= 0 && t <= max_range && u >= 0 && u <= 1) ? t : kInf;
  }
  if (cross(w, d) != 0) return kInf;  // parallel, not on the ray's line
  const double ta = w.dot(d);
  const double tb = (s.b - o).dot(d);
  if (std::max(ta, tb) < 0) return kInf;
  const double t = std::max(0.0, std::min(ta, tb));
  return t <= max_range ? t : kInf;
}

Box2 square_around(const Vec2& p, double r) {
  Box2 b;
  b.min = p - Vec2(r, r);
  b.max = p + Vec2(r, r);
  return b;
}

bool finite_point(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

Result<SegmentIndex> SegmentIndex::build(std::vector<Segment> segments, const SegmentIndexOptions& options) {
  if (!(options.cell_size > 0) || !std::isfinite(options.cell_size))
    return Error{"segment index: cell_size must be a positive finite number of metres, got " +
                 std::to_string(options.cell_size)};
  if (segments.size() >= std::numeric_limits<std::uint32_t>::max())
    return Error{"segment index: " + std::to_string(segments.size()) + " segments (at most 2^32 - 2)"};
  SegmentIndex index;
  Box2 extent;
  std::vector<Box2> boxes;
  boxes.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!finite_point(segments[i].a) || !finite_point(segments[i].b))
      return Error{"segment index: segment " + std::to_string(i) + " has a non-finite coordinate"};
    boxes.push_back(box_of(segments[i]));
    extent.extend(boxes.back());
  }
  index.segments_ = std::move(segments);
  index.crossing_start_.assign(index.segments_.size() + 1, 0);
  if (index.segments_.empty()) return index;

  // Grow the cell until the grid fits in max_cells (a map with a few far-flung walls stays small).
  const Vec2 size = extent.size();
  const double max_cells = static_cast<double>(std::max<std::size_t>(options.max_cells, 1));
  double cell = options.cell_size;
  double nx = 1, ny = 1;
  for (;;) {
    nx = std::max(1.0, std::ceil(size.x() / cell));
    ny = std::max(1.0, std::ceil(size.y() / cell));
    if (nx * ny <= max_cells) break;
    cell *= 1.25;
  }
  index.cell_size_ = cell;
  index.origin_ = extent.min;
  index.nx_ = static_cast<int>(nx);
  index.ny_ = static_cast<int>(ny);

  // Counting pass, then fill: compressed rows, one per cell.
  const std::size_t cells = static_cast<std::size_t>(index.nx_) * static_cast<std::size_t>(index.ny_);
  std::vector<std::size_t> count(cells + 1, 0);
  for (const Box2& b : boxes) {
    const CellRange r = index.cells_of(b);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx) ++count[static_cast<std::size_t>(cy) * index.nx_ + cx + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  if (count[cells] >= std::numeric_limits<std::uint32_t>::max())
    return Error{"segment index: " + std::to_string(count[cells]) +
                 " cell entries (too many for this cell size; choose a larger cell_size)"};
  index.cell_start_.assign(count.begin(), count.end());
  index.cells_.resize(count[cells]);
  for (std::uint32_t id = 0; id < index.segments_.size(); ++id) {
    const CellRange r = index.cells_of(boxes[id]);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx)
        index.cells_[count[static_cast<std::size_t>(cy) * index.nx_ + cx]++] = {index.segments_[id], id, r.x0,
                                                                                r.y0, 0};
  }
  index.find_crossings();
  return index;
}

int SegmentIndex::cell_x(double x) const {
  const double c = std::floor((x - origin_.x()) / cell_size_);
  if (!(c > 0)) return 0;
  return c >= nx_ - 1 ? nx_ - 1 : static_cast<int>(c);
}

int SegmentIndex::cell_y(double y) const {
  const double c = std::floor((y - origin_.y()) / cell_size_);
  if (!(c > 0)) return 0;
  return c >= ny_ - 1 ? ny_ - 1 : static_cast<int>(c);
}

SegmentIndex::CellRange SegmentIndex::cells_of(const Box2& box) const {
  return {cell_x(box.min.x()), cell_y(box.min.y()), cell_x(box.max.x()), cell_y(box.max.y())};
}

template <typename F>
void SegmentIndex::for_each_candidate(const Box2& box, F&& f) const {
  if (segments_.empty() || box.empty()) return;
  const CellRange r = cells_of(box);
  // Each row of the range is one contiguous run of entries, but the rows lie far apart: on a large map
  // a query at a new place would wait for each row's memory in turn. Ask for all of them first.
  for (int cy = r.y0; cy <= r.y1; ++cy)
    __builtin_prefetch(&cell_start_[static_cast<std::size_t>(cy) * nx_ + r.x0]);
  for (int cy = r.y0; cy <= r.y1; ++cy) {
    const std::size_t row = static_cast<std::size_t>(cy) * nx_;
    const CellEntry* first = cells_.data() + cell_start_[row + r.x0];
    const CellEntry* last = cells_.data() + cell_start_[row + r.x1 + 1];
    for (const char* c = reinterpret_cast<const char*>(first); c < reinterpret_cast<const char*>(last);
         c += 64)
      __builtin_prefetch(c);
  }
  for (int cy = r.y0; cy <= r.y1; ++cy) {
    for (int cx = r.x0; cx <= r.x1; ++cx) {
      const std::size_t cell = static_cast<std::size_t>(cy) * nx_ + cx;
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const CellEntry& e = cells_[k];
        // Report once: only in the lowest cell of the overlap of the segment's and the query's ranges.
        if (std::max(e.first_x, r.x0) == cx && std::max(e.first_y, r.y0) == cy) f(e);
      }
    }
  }
}

void SegmentIndex::ids_in_box(const Box2& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  for_each_candidate(box, [&](const CellEntry& e) {
    if (boxes_overlap(box_of(e.segment), box) && segment_meets_box(e.segment, box)) out.push_back(e.id);
  });
}

void SegmentIndex::segments_in_box(const Box2& box, std::vector<IndexedSegment>& out) const {
  out.clear();
  for_each_candidate(box, [&](const CellEntry& e) {
    if (boxes_overlap(box_of(e.segment), box) && segment_meets_box(e.segment, box))
      out.push_back({e.id, e.segment, e.crossed != 0});
  });
}

void SegmentIndex::ids_near(const Vec2& p, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (!(radius >= 0)) return;
  const double r2 = radius * radius;
  for_each_candidate(square_around(p, radius), [&](const CellEntry& e) {
    if (squared_distance(e.segment, p) <= r2) out.push_back(e.id);
  });
}

void SegmentIndex::segments_near(const Vec2& p, double radius, std::vector<IndexedSegment>& out) const {
  out.clear();
  if (!(radius >= 0)) return;
  const double r2 = radius * radius;
  for_each_candidate(square_around(p, radius), [&](const CellEntry& e) {
    if (squared_distance(e.segment, p) <= r2) out.push_back({e.id, e.segment, e.crossed != 0});
  });
}

std::optional<RayHit> SegmentIndex::first_hit(const Vec2& origin, const Vec2& direction,
                                              double max_range) const {
  if (segments_.empty() || !finite_point(origin) || !finite_point(direction) || !(max_range >= 0))
    return std::nullopt;
  const double norm = direction.norm();
  if (norm == 0) return std::nullopt;
  const Vec2 d = direction / norm;
  max_range = std::min(max_range, std::numeric_limits<double>::max());

  // Clip [0, max_range] to the grid's rectangle (slab method).
  const Vec2 lo = origin_;
  const Vec2 hi = origin_ + cell_size_ * Vec2(static_cast<double>(nx_), static_cast<double>(ny_));
  double t_enter = 0, t_exit = max_range;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return std::nullopt;
      continue;
    }
    double t0 = (lo[axis] - origin[axis]) / d[axis];
    double t1 = (hi[axis] - origin[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t_enter > t_exit) return std::nullopt;

  // Walk the cells the ray crosses (Amanatides & Woo), stopping once a hit lies before the cell's exit.
  const Vec2 start = origin + t_enter * d;
  int c[2] = {cell_x(start.x()), cell_y(start.y())};
  const int n[2] = {nx_, ny_};
  int step[2];
  double t_next[2], t_delta[2];
  for (int axis = 0; axis < 2; ++axis) {
    step[axis] = d[axis] > 0 ? 1 : (d[axis] < 0 ? -1 : 0);
    if (step[axis] == 0) {
      t_next[axis] = t_delta[axis] = kInf;
      continue;
    }
    const double boundary = origin_[axis] + (c[axis] + (step[axis] > 0 ? 1 : 0)) * cell_size_;
    t_next[axis] = (boundary - origin[axis]) / d[axis];
    t_delta[axis] = cell_size_ / std::abs(d[axis]);
  }
  double best = kInf;
  std::uint32_t best_id = 0;
  for (;;) {
    const std::size_t cell = static_cast<std::size_t>(c[1]) * nx_ + c[0];
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const std::uint32_t id = cells_[k].id;
      const double t = ray_distance(origin, d, max_range, cells_[k].segment);
      if (t < best || (t == best && id < best_id)) {
        best = t;
        best_id = id;
      }
    }
    const int axis = t_next[0] < t_next[1] ? 0 : 1;
    const double t_cell_exit = t_next[axis];
    if (best <= t_cell_exit || t_cell_exit > t_exit) break;
    c[axis] += step[axis];
    if (c[axis] < 0 || c[axis] >= n[axis]) break;
    t_next[axis] += t_delta[axis];
  }
  if (best == kInf) return std::nullopt;
  return RayHit{best_id, best, origin + best * d};
}

// Several walls crossing at one point must agree on that point bit for bit, or the visibility sweep
// would see some of them switch sides a rounding error before the others. So crossings that coincide on
// some wall (parameters within kSameCrossing) are grouped and share one point, and a crossing that lies
// exactly on a third wall's endpoint (a T-junction at the crossing) takes that endpoint, an input point.
void SegmentIndex::find_crossings() {
  constexpr double kSameCrossing = 1e-12;
  struct Pair {
    std::uint32_t u, w;
    double tu, tw;
    Vec2 point;
    bool exact;  // point is an input endpoint
  };
  std::vector<Pair> pairs;
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const int cx = static_cast<int>(cell % nx_), cy = static_cast<int>(cell / nx_);
    for (std::uint32_t i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
      for (std::uint32_t j = i + 1; j < cell_start_[cell + 1]; ++j) {
        const CellEntry &eu = cells_[i], &ew = cells_[j];
        // Each pair once: in the lowest cell both are registered in.
        if (std::max(eu.first_x, ew.first_x) != cx || std::max(eu.first_y, ew.first_y) != cy) continue;
        const Segment &su = eu.segment, &sw = ew.segment;
        if (!boxes_overlap(box_of(su), box_of(sw))) continue;
        const std::uint32_t u = eu.id, w = ew.id;
        if (!properly_cross(su, sw)) continue;
        const double tu = crossing_param(su, sw);
        pairs.push_back({u, w, tu, crossing_param(sw, su), su.a + tu * (su.b - su.a), false});
      }
    }
  }
  for (Pair& pair : pairs) {
    const Vec2 p = pair.point;
    const double r = 1e-9 * (1 + p.cwiseAbs().maxCoeff());
    Box2 near;
    near.extend(p);
    near = near.inflated(r);
    for_each_candidate(near, [&](const CellEntry& entry) {
      for (const Vec2& e : {entry.segment.a, entry.segment.b})
        if (!pair.exact && side_of_line(segments_[pair.u], e) == 0 &&
            side_of_line(segments_[pair.w], e) == 0) {
          pair.point = e;
          pair.exact = true;
        }
    });
  }

  std::vector<std::uint32_t> parent(pairs.size());
  for (std::uint32_t k = 0; k < pairs.size(); ++k) parent[k] = k;
  auto root = [&](std::uint32_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  struct Record {
    std::uint32_t wall;
    double t;
    std::uint32_t other;
    std::uint32_t pair;
  };
  std::vector<Record> records;
  records.reserve(2 * pairs.size());
  for (std::uint32_t k = 0; k < pairs.size(); ++k) {
    records.push_back({pairs[k].u, pairs[k].tu, pairs[k].w, k});
    records.push_back({pairs[k].w, pairs[k].tw, pairs[k].u, k});
  }
  std::sort(records.begin(), records.end(), [](const Record& l, const Record& r) {
    if (l.wall != r.wall) return l.wall < r.wall;
    return l.t != r.t ? l.t < r.t : l.other < r.other;
  });
  for (std::size_t i = 0; i + 1 < records.size(); ++i)
    if (records[i].wall == records[i + 1].wall && records[i + 1].t - records[i].t <= kSameCrossing)
      parent[root(records[i].pair)] = root(records[i + 1].pair);
  // One point per group, an exact one when the group has it.
  for (std::uint32_t k = 0; k < pairs.size(); ++k) {
    Pair& rep = pairs[root(k)];
    if (pairs[k].exact && !rep.exact) {
      rep.point = pairs[k].point;
      rep.exact = true;
    }
  }

  std::fill(crossing_start_.begin(), crossing_start_.end(), 0);
  for (const Record& r : records) ++crossing_start_[r.wall + 1];
  for (std::size_t i = 0; i + 1 < crossing_start_.size(); ++i) crossing_start_[i + 1] += crossing_start_[i];
  crossings_.clear();
  crossings_.reserve(records.size());
  for (const Record& r : records) crossings_.push_back({r.t, r.other, pairs[root(r.pair)].point});
  for (CellEntry& e : cells_) e.crossed = crossing_start_[e.id + 1] > crossing_start_[e.id] ? 1 : 0;
}

std::size_t SegmentIndex::memory_bytes() const {
  return segments_.capacity() * sizeof(Segment) + cells_.capacity() * sizeof(CellEntry) +
         (cell_start_.capacity() + crossing_start_.capacity()) * sizeof(std::uint32_t) +
         crossings_.capacity() * sizeof(WallCrossing);
}

}  // namespace lineloc

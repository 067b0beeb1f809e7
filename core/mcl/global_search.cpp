#include "core/mcl/global_search.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>

namespace lineloc {

Status validate(const GlobalSearchOptions& o) {
  if (!(o.position_step > 0)) return Error{"global_search.position_step must be positive"};
  if (!(o.heading_step_deg > 0 && o.heading_step_deg <= 90)) {
    return Error{"global_search.heading_step_deg must be in (0, 90]"};
  }
  if (!(o.sigma > 0)) return Error{"global_search.sigma must be positive"};
  if (o.max_samples < 10) return Error{"global_search.max_samples must be at least 10"};
  if (o.top_k < 1) return Error{"global_search.top_k must be at least 1"};
  return ok_status();
}

namespace {

// The candidate positions: a grid over the region, without the positions deep inside buildings or outside
// the disc. The lattice keeps the grid's shape, so that the branch-and-bound search can take blocks of it.
struct Lattice {
  Vec2 origin = Vec2::Zero();
  double step = 1;
  int nx = 0, ny = 0;
  std::vector<int> index;      // per node: its position's index, -1 where it has none
  std::vector<int> valid_sum;  // (nx + 1) x (ny + 1) prefix counts of the nodes that have one

  // Nodes with a position in [i0, i1) x [j0, j1), clipped to the lattice.
  int count(int i0, int j0, int i1, int j1) const {
    i0 = std::clamp(i0, 0, nx), i1 = std::clamp(i1, 0, nx), j0 = std::clamp(j0, 0, ny),
    j1 = std::clamp(j1, 0, ny);
    const auto at = [&](int i, int j) { return valid_sum[static_cast<size_t>(j) * (nx + 1) + i]; };
    return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
  }
};

std::vector<Vec2> candidate_positions(const DistanceField& field, const SearchRegion& region, double step,
                                      Lattice* lattice = nullptr) {
  std::vector<Vec2> out;
  if (region.box.empty()) return out;
  const int nx = static_cast<int>(std::floor(region.box.size().x() / step)) + 1;
  const int ny = static_cast<int>(std::floor(region.box.size().y() / step)) + 1;
  if (lattice) {
    *lattice = Lattice{region.box.min, step, nx, ny, std::vector<int>(static_cast<size_t>(nx) * ny, -1), {}};
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 p = region.box.min + Vec2(i * step, j * step);
      if (region.centre && (p - *region.centre).norm() > region.radius) continue;
      if (field.deep_inside(p.x(), p.y())) continue;
      if (lattice) lattice->index[static_cast<size_t>(j) * nx + i] = static_cast<int>(out.size());
      out.push_back(p);
    }
  }
  if (lattice) {
    lattice->valid_sum.assign(static_cast<size_t>(nx + 1) * (ny + 1), 0);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const size_t at = static_cast<size_t>(j + 1) * (nx + 1) + (i + 1);
        lattice->valid_sum[at] = (lattice->index[static_cast<size_t>(j) * nx + i] >= 0 ? 1 : 0) +
                                 lattice->valid_sum[at - 1] + lattice->valid_sum[at - (nx + 1)] -
                                 lattice->valid_sum[at - (nx + 1) - 1];
      }
    }
  }
  return out;
}

// The search scores few samples, so it takes the most building-like ones: of the samples ranked by building
// weight (building_like), the best third (at least max_samples), then an even stride over them in their
// original (angular) order. Trees the classifier half-believes are what make a coarse search pick far places.
// The building weight without the spread weighting: ranking by the spread-weighted one would keep only
// the nearest walls, too few to tell places apart.
float building_like(const ScanSample& s) { return s.weight / s.spread; }

}  // namespace

ScanSamples search_samples(const ScanSamples& in, int max_samples) {
  if (static_cast<int>(in.samples.size()) <= max_samples) return in;
  std::vector<size_t> order(in.samples.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const size_t pool = std::max(static_cast<size_t>(max_samples), in.samples.size() / 3);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return building_like(in.samples[a]) > building_like(in.samples[b]);
  });
  order.resize(pool);
  std::sort(order.begin(), order.end());
  ScanSamples out;
  const double stride = static_cast<double>(pool) / max_samples;
  for (int i = 0; i < max_samples; ++i)
    out.samples.push_back(in.samples[order[static_cast<size_t>(i * stride)]]);
  for (const ScanSample& s : out.samples) out.total_weight += s.weight;
  return out;
}

std::vector<Candidate> global_search(const FieldLikelihood& likelihood, const ScanSamples& scan,
                                     const SearchRegion& region, const GlobalSearchOptions& o,
                                     const Executor& executor) {
  return global_search(likelihood, likelihood.prepare(search_samples(scan, o.max_samples), o.sigma), region,
                       o, executor);
}

namespace {

constexpr int kDistanceLevels = DistanceField::kDistanceMask + 1;

// One scan's score at one heading: the samples rotated once, then a pose's score is one lookup per sample.
// Both searches score through it, so the branch-and-bound search returns bit for bit what the exhaustive
// one does.
class HeadingScorer {
 public:
  HeadingScorer(const DistanceField& field, const PreparedScan& prepared)
      : field_(field), prepared_(prepared) {
    const size_t rows = prepared.lut.size() / 256;
    // bound_[row][d]: the best a sample of that row can score at a cell whose distance is d steps or more,
    // inside bit or not. A sample's score only goes down as its wall gets farther, but the free cells'
    // rows and the inside penalty make that a maximum over the rest of the row, not the entry at d.
    bound_.resize(rows * kDistanceLevels);
    for (size_t r = 0; r < rows; ++r) {
      float best = -std::numeric_limits<float>::infinity();
      for (int d = kDistanceLevels - 1; d >= 0; --d) {
        const float* row = prepared.lut.data() + r * 256;
        best = std::max({best, row[d], row[d | DistanceField::kInsideBit]});
        bound_[r * kDistanceLevels + d] = best;
      }
    }
    terms_never_positive_ =
        std::all_of(prepared.lut.begin(), prepared.lut.end(), [](float v) { return v <= 0; }) &&
        std::all_of(prepared.weight.begin(), prepared.weight.end(), [](float v) { return v >= 0; });
    bound_offset_.reserve(prepared.lut_offset.size());
    for (int off : prepared.lut_offset) bound_offset_.push_back(off / 256 * kDistanceLevels);
    rx_.resize(prepared.x.size());
    ry_.resize(prepared.x.size());
  }

  void set_heading(double theta) {
    const double inv_res = field_.inv_resolution();
    const double c = std::cos(theta), s = std::sin(theta);
    for (size_t i = 0; i < rx_.size(); ++i) {
      rx_[i] = static_cast<float>((c * prepared_.x[i] - s * prepared_.y[i]) * inv_res);
      ry_[i] = static_cast<float>((s * prepared_.x[i] + c * prepared_.y[i]) * inv_res);
    }
  }

  float score(const Vec2& position) const {
    return score_unless_below(position, -std::numeric_limits<float>::infinity());
  }

  // The score, or -infinity as soon as it is sure to end below `floor`. Every term is at most zero (a
  // log-likelihood, a penalty), so the running sum only falls, in float arithmetic too: once it is below
  // the floor, so is the score.
  float score_unless_below(const Vec2& position, float floor) const {
    const float px = static_cast<float>((position.x() - field_.origin().x()) * field_.inv_resolution());
    const float py = static_cast<float>((position.y() - field_.origin().y()) * field_.inv_resolution());
    const long w = field_.width(), h = field_.height();
    const uint8_t* cells = field_.cells();
    const float inv_total = static_cast<float>(prepared_.inv_total_weight);
    if (!terms_never_positive_) floor = -std::numeric_limits<float>::infinity();
    float acc = 0;
    for (size_t i = 0; i < rx_.size(); ++i) {
      const float gx = px + rx_[i], gy = py + ry_[i];
      const long ix = static_cast<long>(gx), iy = static_cast<long>(gy);
      const bool inside = gx >= 0 && gy >= 0 && ix < w && iy < h;
      const uint8_t q = inside ? cells[iy * w + ix] : DistanceField::kOutsideField;
      acc += prepared_.weight[i] * prepared_.lut[prepared_.lut_offset[i] + q];
      if ((i & 15) == 15 && acc * inv_total < floor) return -std::numeric_limits<float>::infinity();
    }
    return acc * inv_total;
  }

  // At least the score of every position within `steps` distance steps of `centre` (in the field's
  // quantized distance, cell rounding included): the field is a Euclidean distance transform, so a sample
  // moved by r metres is at most r nearer a wall. beyond_is_far: a point beyond the field may stand for a
  // cell just inside it, which is saturated only when the field's margin exceeds the saturation distance.
  // Like score_unless_below, -infinity once the bound is sure to end below `floor`.
  float bound(const Vec2& centre, int steps, bool beyond_is_far, float floor) const {
    const float inv_total = static_cast<float>(prepared_.inv_total_weight);
    if (!terms_never_positive_) floor = -std::numeric_limits<float>::infinity();
    const float px = static_cast<float>((centre.x() - field_.origin().x()) * field_.inv_resolution());
    const float py = static_cast<float>((centre.y() - field_.origin().y()) * field_.inv_resolution());
    const long w = field_.width(), h = field_.height();
    const uint8_t* cells = field_.cells();
    const int beyond = beyond_is_far ? std::max(0, DistanceField::kDistanceMask - steps) : 0;
    float acc = 0;
    for (size_t i = 0; i < rx_.size(); ++i) {
      const float gx = px + rx_[i], gy = py + ry_[i];
      const long ix = static_cast<long>(gx), iy = static_cast<long>(gy);
      const bool inside = gx >= 0 && gy >= 0 && ix < w && iy < h;
      const int d =
          inside ? std::max(0, (cells[iy * w + ix] & DistanceField::kDistanceMask) - steps) : beyond;
      acc += prepared_.weight[i] * bound_[bound_offset_[i] + d];
      if ((i & 15) == 15 && acc * inv_total < floor) return -std::numeric_limits<float>::infinity();
    }
    return acc * inv_total;
  }

 private:
  const DistanceField& field_;
  const PreparedScan& prepared_;
  std::vector<float> bound_;
  std::vector<int> bound_offset_;
  std::vector<float> rx_, ry_;
  bool terms_never_positive_ = false;
};

struct Scored {
  float score;
  uint32_t index;  // heading * positions + position: ties broken by it, so any executor gives one result
};
bool better(const Scored& a, const Scored& b) {
  return a.score > b.score || (a.score == b.score && a.index < b.index);
}

std::vector<Candidate> best_candidates(std::vector<Scored> scored, size_t k,
                                       const std::vector<Vec2>& positions, int n_headings) {
  k = std::min(k, scored.size());
  std::partial_sort(scored.begin(), scored.begin() + static_cast<long>(k), scored.end(), better);
  std::vector<Candidate> result;
  result.reserve(k);
  const size_t n_pos = positions.size();
  for (size_t r = 0; r < k; ++r) {
    const size_t heading = scored[r].index / n_pos, p = scored[r].index % n_pos;
    result.push_back({Pose2{positions[p].x(), positions[p].y(),
                            -M_PI + static_cast<double>(heading) * 2.0 * M_PI / n_headings},
                      scored[r].score});
  }
  return result;
}

int heading_count(const GlobalSearchOptions& o) {
  return std::max(1, static_cast<int>(std::lround(360.0 / o.heading_step_deg)));
}
double heading_angle(int k, int n_headings) { return -M_PI + k * 2.0 * M_PI / n_headings; }

// The best k seen by one task; its worst is a lower bound on the k-th best score of the whole search.
class TopK {
 public:
  explicit TopK(size_t k) : k_(k) {}
  bool full() const { return heap_.size() >= k_; }
  float worst() const { return heap_.front().score; }
  void offer(const Scored& s) {
    if (!full()) {
      heap_.push_back(s);
      std::push_heap(heap_.begin(), heap_.end(), better);
    } else if (better(s, heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), better);
      heap_.back() = s;
      std::push_heap(heap_.begin(), heap_.end(), better);
    }
  }
  std::vector<Scored>& items() { return heap_; }

 private:
  size_t k_;
  std::vector<Scored> heap_;  // a heap whose front is the worst kept
};

// A shared floor under the k-th best score: the best of the tasks' own k-th bests. Every task's k-th best
// is at most the whole search's, so a block whose bound lies below the floor cannot hold a winner. The
// floor only decides how much is pruned, never what is returned.
class SharedFloor {
 public:
  float get() const { return value_.load(std::memory_order_relaxed); }
  void raise(float v) {
    float cur = value_.load(std::memory_order_relaxed);
    while (v > cur && !value_.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
    }
  }

 private:
  std::atomic<float> value_{-std::numeric_limits<float>::infinity()};
};

// Branch and bound over blocks of the lattice at one heading (as in Hess et al. 2016, "Real-time loop
// closure in 2D LIDAR SLAM", but for the best k instead of the best one): a block of 2^L x 2^L positions is
// opened only when the bound at its centre can still beat the k-th best found.
class BlockSearch {
 public:
  BlockSearch(const HeadingScorer& scorer, const Lattice& lattice, const DistanceField& field, int top_level,
              bool beyond_is_far, uint32_t index_base, TopK& top, SharedFloor& floor)
      : scorer_(scorer),
        lattice_(lattice),
        beyond_is_far_(beyond_is_far),
        index_base_(index_base),
        top_(top),
        floor_(floor) {
    // A block's positions lie within its half-diagonal of its centre; the cell a sample falls in moves up
    // to one more cell diagonal, and rounding the distance to steps costs one step more.
    for (int level = 0; level <= top_level; ++level) {
      const double half_diagonal = lattice.step * ((1 << level) - 1) * M_SQRT1_2;
      const double reach = half_diagonal + M_SQRT2 * field.resolution() + 1e-3;
      steps_.push_back(static_cast<int>(std::ceil(reach / field.distance_step())) + 1);
    }
  }

  void run(int top_level) {
    const int size = 1 << top_level;
    std::vector<std::pair<float, std::pair<int, int>>> roots;
    for (int j0 = 0; j0 < lattice_.ny; j0 += size) {
      for (int i0 = 0; i0 < lattice_.nx; i0 += size) {
        if (lattice_.count(i0, j0, i0 + size, j0 + size) == 0) continue;
        roots.push_back({block_bound(top_level, i0, j0), {i0, j0}});
      }
    }
    // In raster order, not best first: neighbouring blocks read neighbouring cells, and jumping about the
    // map made every lookup a cache miss (three times slower than the exhaustive search, not faster).
    for (const auto& [b, ij] : roots) {
      if (b < floor()) continue;
      open(top_level, ij.first, ij.second);
    }
  }

  long bounds_taken() const { return bounds_; }
  long scores_taken() const { return scores_; }

 private:
  float floor() const { return top_.full() ? std::max(top_.worst(), floor_.get()) : floor_.get(); }

  float block_bound(int level, int i0, int j0) {
    ++bounds_;
    const double half = 0.5 * ((1 << level) - 1) * lattice_.step;
    const Vec2 centre = lattice_.origin + Vec2(i0 * lattice_.step + half, j0 * lattice_.step + half);
    return scorer_.bound(centre, steps_[static_cast<size_t>(level)], beyond_is_far_, floor());
  }

  void leaf(int i, int j) {
    if (i >= lattice_.nx || j >= lattice_.ny) return;
    const int p = lattice_.index[static_cast<size_t>(j) * lattice_.nx + i];
    if (p < 0) return;
    ++scores_;
    const Vec2 position = lattice_.origin + Vec2(i * lattice_.step, j * lattice_.step);
    const float s = scorer_.score_unless_below(position, floor());
    if (s < floor()) return;
    top_.offer({s, index_base_ + static_cast<uint32_t>(p)});
    if (top_.full()) floor_.raise(top_.worst());
  }

  // Opens the block at (i0, j0) of this level: its four children, the most promising first.
  void open(int level, int i0, int j0) {
    const int half = 1 << (level - 1);
    const int ci[4] = {i0, i0 + half, i0, i0 + half}, cj[4] = {j0, j0, j0 + half, j0 + half};
    if (level == 1) {
      for (int c = 0; c < 4; ++c) leaf(ci[c], cj[c]);
      return;
    }
    std::pair<float, int> children[4];
    int n = 0;
    for (int c = 0; c < 4; ++c) {
      if (lattice_.count(ci[c], cj[c], ci[c] + half, cj[c] + half) == 0) continue;
      children[n++] = {block_bound(level - 1, ci[c], cj[c]), c};
    }
    // Insertion sort of at most four (std::sort on a 4-array trips GCC 12's -Warray-bounds).
    for (int a = 1; a < n; ++a) {
      for (int b = a; b > 0 && children[b].first > children[b - 1].first; --b)
        std::swap(children[b], children[b - 1]);
    }
    for (int k = 0; k < n; ++k) {
      if (children[k].first < floor()) break;
      open(level - 1, ci[children[k].second], cj[children[k].second]);
    }
  }

  const HeadingScorer& scorer_;
  const Lattice& lattice_;
  bool beyond_is_far_;
  uint32_t index_base_;
  TopK& top_;
  SharedFloor& floor_;
  std::vector<int> steps_;  // per level: the distance steps a sample may come nearer a wall within a block
  long bounds_ = 0, scores_ = 0;
};

// Whether a point beyond the field reads like every field cell within `reach` of it: saturated. The field
// extends past the map's walls by its margin on every side.
bool beyond_reads_saturated(const DistanceField& field, double reach) {
  const Box2& walls = field.map_extent();
  if (walls.empty()) return true;
  const Vec2 field_max = field.origin() + Vec2(field.width(), field.height()) * field.resolution();
  const double gap = std::min({walls.min.x() - field.origin().x(), walls.min.y() - field.origin().y(),
                               field_max.x() - walls.max.x(), field_max.y() - walls.max.y()});
  return gap - reach > (DistanceField::kDistanceMask + 1) * field.distance_step();
}

// The largest block level whose blocks reach no more than 5 m from their centre: wider blocks bound too
// loosely to prune, and only cost their bounds (measured on the campus: 4 x 4 blocks of 2 m steps did best).
int top_block_level(double step) {
  int level = 1;
  while (level < 6 && ((1 << (level + 1)) - 1) * step * M_SQRT1_2 <= 5.0) ++level;
  return level;
}

}  // namespace

std::vector<Candidate> global_search(const FieldLikelihood& likelihood, const PreparedScan& prepared,
                                     const SearchRegion& region, const GlobalSearchOptions& o,
                                     const Executor& executor) {
  const DistanceField& field = likelihood.field();
  Lattice lattice;
  const std::vector<Vec2> positions = candidate_positions(field, region, o.position_step, &lattice);
  const int n_headings = heading_count(o);
  const size_t n_pos = positions.size();
  if (n_pos == 0 || prepared.size() == 0) return {};
  const size_t k = std::min(static_cast<size_t>(o.top_k), n_pos * static_cast<size_t>(n_headings));
  const int top_level = top_block_level(o.position_step);
  const double top_reach =
      ((1 << top_level) - 1) * o.position_step * M_SQRT1_2 + M_SQRT2 * field.resolution();
  const bool beyond_is_far = beyond_reads_saturated(field, top_reach);
  SharedFloor floor;
  // Each chunk keeps one best-k over its headings and leaves it at its first heading's slot: state owned
  // by its own indices, as the Executor asks.
  std::vector<std::vector<Scored>> kept_by_chunk(static_cast<size_t>(n_headings));
  executor.parallel_tasks(n_headings, [&](int begin, int end) {
    HeadingScorer scorer(field, prepared);
    TopK top(k);
    for (int h = begin; h < end; ++h) {
      scorer.set_heading(heading_angle(h, n_headings));
      BlockSearch search(scorer, lattice, field, top_level, beyond_is_far,
                         static_cast<uint32_t>(static_cast<size_t>(h) * n_pos), top, floor);
      search.run(top_level);
    }
    kept_by_chunk[static_cast<size_t>(begin)] = std::move(top.items());
  });
  std::vector<Scored> kept;
  for (const std::vector<Scored>& part : kept_by_chunk) kept.insert(kept.end(), part.begin(), part.end());
  return best_candidates(std::move(kept), k, positions, n_headings);
}

std::vector<Candidate> global_search_exhaustive(const FieldLikelihood& likelihood,
                                                const PreparedScan& prepared, const SearchRegion& region,
                                                const GlobalSearchOptions& o, const Executor& executor) {
  const DistanceField& field = likelihood.field();
  const std::vector<Vec2> positions = candidate_positions(field, region, o.position_step);
  const int n_headings = heading_count(o);
  const size_t n_pos = positions.size();
  if (n_pos == 0 || prepared.size() == 0) return {};
  std::vector<Scored> scored(static_cast<size_t>(n_headings) * n_pos);
  executor.parallel_tasks(n_headings, [&](int begin, int end) {
    HeadingScorer scorer(field, prepared);
    for (int h = begin; h < end; ++h) {
      scorer.set_heading(heading_angle(h, n_headings));
      for (size_t p = 0; p < n_pos; ++p) {
        const size_t at = static_cast<size_t>(h) * n_pos + p;
        scored[at] = {scorer.score(positions[p]), static_cast<uint32_t>(at)};
      }
    }
  });
  return best_candidates(std::move(scored), static_cast<size_t>(o.top_k), positions, n_headings);
}

}  // namespace lineloc

// The paper's sensor model: the visible parts of the map's walls (hidden-line removal from the particle's
// position, orientation-free so cached by position) are placed by the particle's pose over the smoothed
// local grid; the score is the mean grid value along them. Kept for fidelity and for the ablation; DESIGN.md
// §4 measured its peak to be shallow, which is why the likelihood field is the default.
//
// Cost: visible lines are pre-sampled per position cell (every sample_spacing metres, world frame), so
// scoring a pose is one rigid transform and one bilinear lookup per sample point.
#pragma once

#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/common/executor.hpp"
#include "core/common/result.hpp"
#include "core/map/segment_index.hpp"
#include "core/scan/local_grid.hpp"
#include "core/visibility/visibility_cache.hpp"

namespace lineloc {

struct PaperLikelihoodOptions {
  double max_range = 40.0;       // metres: walls farther than this are not expected to be seen
  double sample_spacing = 0.1;   // metres between pre-sampled points (the grid's cell)
  double visibility_cell = 0.5;  // metres: positions in one cell share one visible set
  std::size_t max_cells = 8192;  // pre-sampled cells kept between calls (cleared past this)
  double epsilon = 0.02;         // log-likelihood = log(epsilon + mean grid value)
};

Status validate(const PaperLikelihoodOptions& options);

// World-frame sample points along the walls visible from one position cell.
struct VisibleSamples {
  std::vector<float> x, y;
};

class PaperLikelihood {
 public:
  static Result<std::unique_ptr<PaperLikelihood>> create(const std::vector<Segment>& walls,
                                                         const PaperLikelihoodOptions& options);

  void set_grid(LocalGrid grid) { grid_ = std::move(grid); }
  const LocalGrid& grid() const { return grid_; }

  // Mean smoothed grid value along the visible samples placed by `pose` (0 when nothing is visible).
  float mean_along(const VisibleSamples& samples, const Pose2& pose) const;
  // log(epsilon + mean_along) for every pose. Visible sets are gathered serially (the caches are not
  // thread-safe), then poses are scored through the executor.
  void score_all(std::span<const Pose2> poses, std::span<double> out, const Executor& executor);
  // The visible sample points for a position (computes and caches them).
  const VisibleSamples& samples_at(const Vec2& p);
  // For every pose: mean_along its visible samples (the share of its visible wall the grid confirms, when
  // the grid reads ~1 on a wall). Gathered serially like score_all.
  void coverage_all(std::span<const Pose2> poses, std::span<double> coverage, const Executor& executor);
  // The visible samples of every pose, gathered serially (the caches are not thread-safe); valid until the
  // next call of this, score_all or coverage_all.
  const std::vector<const VisibleSamples*>& visible_sets(std::span<const Pose2> poses);
  double sample_spacing() const { return options_.sample_spacing; }

 private:
  PaperLikelihood(SegmentIndex index, const PaperLikelihoodOptions& options);
  uint64_t key_of(const Vec2& p) const;

  PaperLikelihoodOptions options_;
  SegmentIndex index_;
  std::unique_ptr<VisibilityCache> visibility_;
  std::unordered_map<uint64_t, VisibleSamples> samples_;
  LocalGrid grid_;
  std::vector<const VisibleSamples*> per_pose_;
};

}  // namespace lineloc

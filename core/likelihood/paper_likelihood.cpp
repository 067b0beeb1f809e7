#include "core/likelihood/paper_likelihood.hpp"

#include <cmath>

namespace lineloc {

Status validate(const PaperLikelihoodOptions& o) {
  if (!(o.max_range > 0)) return Error{"paper.max_range must be positive"};
  if (!(o.sample_spacing > 0)) return Error{"paper.sample_spacing must be positive"};
  if (!(o.visibility_cell > 0)) return Error{"paper.visibility_cell must be positive"};
  if (o.max_cells < 1) return Error{"paper.max_cells must be at least 1"};
  if (!(o.epsilon > 0)) return Error{"paper.epsilon must be positive"};
  return ok_status();
}

PaperLikelihood::PaperLikelihood(SegmentIndex index, const PaperLikelihoodOptions& options)
    : options_(options), index_(std::move(index)) {}

Result<std::unique_ptr<PaperLikelihood>> PaperLikelihood::create(const std::vector<Segment>& walls,
                                                                 const PaperLikelihoodOptions& options) {
  if (Status s = validate(options); !s.ok()) return s.error();
  auto index = SegmentIndex::build(walls);
  if (!index.ok()) return index.error();
  std::unique_ptr<PaperLikelihood> p(new PaperLikelihood(std::move(index.value()), options));
  // The visibility cache quantizes like we do, so one of its cells is one of ours.
  auto cache = VisibilityCache::create(
      p->index_, options.max_range,
      VisibilityCacheOptions{.cell_size = options.visibility_cell, .max_entries = options.max_cells});
  if (!cache.ok()) return cache.error();
  p->visibility_ = std::make_unique<VisibilityCache>(std::move(cache.value()));
  return p;
}

uint64_t PaperLikelihood::key_of(const Vec2& p) const {
  const auto ix = static_cast<int64_t>(std::floor(p.x() / options_.visibility_cell));
  const auto iy = static_cast<int64_t>(std::floor(p.y() / options_.visibility_cell));
  return (static_cast<uint64_t>(ix) << 32) ^ static_cast<uint64_t>(iy & 0xFFFFFFFF);
}

const VisibleSamples& PaperLikelihood::samples_at(const Vec2& p) {
  const uint64_t key = key_of(p);
  if (auto it = samples_.find(key); it != samples_.end()) return it->second;
  const Vec2 centre((std::floor(p.x() / options_.visibility_cell) + 0.5) * options_.visibility_cell,
                    (std::floor(p.y() / options_.visibility_cell) + 0.5) * options_.visibility_cell);
  VisibleSamples s;
  const double r2 = options_.max_range * options_.max_range;
  for (const VisiblePiece& piece : visibility_->visible_from(p)) {
    const double len = piece.length();
    const int n = std::max(1, static_cast<int>(len / options_.sample_spacing));
    for (int k = 0; k < n; ++k) {
      const Vec2 q = piece.a + (piece.b - piece.a) * ((k + 0.5) / n);
      if ((q - centre).squaredNorm() > r2) continue;  // the cache's lookup range is a little wider
      s.x.push_back(static_cast<float>(q.x()));
      s.y.push_back(static_cast<float>(q.y()));
    }
  }
  return samples_.emplace(key, std::move(s)).first->second;
}

float PaperLikelihood::mean_along(const VisibleSamples& s, const Pose2& pose) const {
  const int n = static_cast<int>(s.x.size());
  if (n == 0) return 0.0f;
  // Robot frame r = R^T (q - t), in grid cell units.
  const float c = static_cast<float>(std::cos(pose.theta)), sn = static_cast<float>(std::sin(pose.theta));
  const float inv = grid_.inv_cell(), ctr = grid_.centre();
  const float tx = static_cast<float>(pose.x), ty = static_cast<float>(pose.y);
  float acc = 0;
  for (int i = 0; i < n; ++i) {
    const float dx = s.x[i] - tx, dy = s.y[i] - ty;
    acc += grid_.bilinear((c * dx + sn * dy) * inv + ctr, (-sn * dx + c * dy) * inv + ctr);
  }
  return acc / static_cast<float>(n);
}

const std::vector<const VisibleSamples*>& PaperLikelihood::visible_sets(std::span<const Pose2> poses) {
  if (samples_.size() > options_.max_cells) samples_.clear();
  per_pose_.resize(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) per_pose_[i] = &samples_at(poses[i].translation());
  return per_pose_;
}

void PaperLikelihood::score_all(std::span<const Pose2> poses, std::span<double> out,
                                const Executor& executor) {
  visible_sets(poses);
  executor.parallel_for(static_cast<int>(poses.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
      out[i] = std::log(options_.epsilon + mean_along(*per_pose_[i], poses[i]));
  });
}

void PaperLikelihood::coverage_all(std::span<const Pose2> poses, std::span<double> coverage,
                                   const Executor& executor) {
  visible_sets(poses);
  executor.parallel_for(static_cast<int>(poses.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) coverage[i] = mean_along(*per_pose_[i], poses[i]);
  });
}

}  // namespace lineloc

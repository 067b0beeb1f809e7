#include "core/mcl/sensor_model.hpp"

#include <algorithm>

namespace lineloc {

Result<std::unique_ptr<SensorModelImpl>> SensorModelImpl::create(const LineMap& map,
                                                                 const LocalizerOptions& options) {
  auto field = DistanceField::build(map, options.field);
  if (!field.ok()) return field.error();
  std::unique_ptr<SensorModelImpl> m(new SensorModelImpl());
  m->model_ = options.sensor_model;
  m->field_ = std::make_unique<DistanceField>(std::move(field.value()));
  m->likelihood_ = std::make_unique<FieldLikelihood>(*m->field_, options.likelihood);
  if (options.likelihood.inside_floor_only && !options.likelihood.search_inside_floor_only) {
    FieldLikelihoodOptions whole = options.likelihood;
    whole.inside_floor_only = false;
    m->search_likelihood_ = std::make_unique<FieldLikelihood>(*m->field_, whole);
  }
  m->walls_ = map.walls();
  m->paper_options_ = options.paper;
  m->field_options_ = options.likelihood;
  if (m->model_ == SensorModel::kPaper) {
    auto paper = PaperLikelihood::create(map.walls(), options.paper);
    if (!paper.ok()) return paper.error();
    m->paper_ = std::move(paper.value());
  }
  m->grid_options_ = options.local_grid;
  m->grid_options_.use_building = options.samples.use_building;
  m->grid_options_.min_height = options.samples.min_height;
  m->grid_options_.max_height = options.samples.max_height;
  return m;
}

void SensorModelImpl::prepare(const OmniScan& scan, const ScanSamples& samples) {
  prepared_ = likelihood_->prepare(samples);
  if (paper_) paper_->set_grid(LocalGrid::build(scan, grid_options_));
  scan_ = &scan;
  coverage_grid_ready_ = false;
  if (field_options_.unseen_wall_cost > 0) {
    seen_ = SeenMask(samples, paper_options_.max_range + 1.0, field_options_.unseen_wall_spacing,
                     field_options_.unseen_wall_seen_radius);
  }
}

bool SensorModelImpl::ensure_coverage_model() {
  if (coverage_) return true;
  auto paper = PaperLikelihood::create(walls_, paper_options_);
  if (!paper.ok()) return false;  // options were validated at create(); nothing to check against otherwise
  coverage_ = std::move(paper.value());
  return true;
}

double SensorModelImpl::visible_wall_metres(const Vec2& p) {
  if (!ensure_coverage_model()) return 0.0;
  return static_cast<double>(coverage_->samples_at(p).x.size()) * coverage_->sample_spacing();
}

bool SensorModelImpl::ensure_coverage_grid() {
  if (!ensure_coverage_model()) return false;
  if (!coverage_grid_ready_ && scan_) {
    coverage_->set_grid(paper_ ? paper_->grid() : LocalGrid::build(*scan_, grid_options_));
    coverage_grid_ready_ = true;
  }
  return coverage_grid_ready_;
}

void SensorModelImpl::charge_unseen_wall(std::span<const Pose2> poses, std::span<double> out,
                                         const Executor& executor) {
  const double cost = field_options_.unseen_wall_cost;
  if (!(cost > 0)) return;
  if (!unseen_) {
    // Its own visible sets, sampled more coarsely than the paper model's: it asks how much of the visible
    // wall the scan confirms, not where exactly it lies, and it runs for every particle.
    PaperLikelihoodOptions o = paper_options_;
    o.sample_spacing = field_options_.unseen_wall_spacing;
    auto model = PaperLikelihood::create(walls_, o);
    if (!model.ok()) return;  // options were validated at create()
    unseen_ = std::move(model.value());
  }
  const std::vector<const VisibleSamples*>& visible = unseen_->visible_sets(poses);
  const double spacing = unseen_->sample_spacing();
  executor.parallel_for(static_cast<int>(poses.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const VisibleSamples& v = *visible[i];
      const double metres = static_cast<double>(v.x.size()) * spacing;
      out[i] -= cost * (1.0 - seen_.share_seen(v.x, v.y, poses[i])) * metres;
    }
  });
}

void SensorModelImpl::coverage_all(std::span<const Pose2> poses, std::span<double> out,
                                   const Executor& executor) {
  if (!ensure_coverage_grid()) {
    std::fill(out.begin(), out.end(), 0.0);
    return;
  }
  coverage_->coverage_all(poses, out, executor);
}

void SensorModelImpl::score_all(std::span<const Pose2> poses, std::span<double> out,
                                const Executor& executor) {
  if (paper_) {
    paper_->score_all(poses, out, executor);
    return;
  }
  likelihood_->score_all(prepared_, poses, out, executor);
  charge_unseen_wall(poses, out, executor);
}

}  // namespace lineloc

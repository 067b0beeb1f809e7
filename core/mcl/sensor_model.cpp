#include "core/mcl/sensor_model.hpp"

namespace lineloc {

Result<std::unique_ptr<SensorModelImpl>> SensorModelImpl::create(const LineMap& map,
                                                                 const LocalizerOptions& options) {
  auto field = DistanceField::build(map, options.field);
  if (!field.ok()) return field.error();
  std::unique_ptr<SensorModelImpl> m(new SensorModelImpl());
  m->model_ = options.sensor_model;
  m->field_ = std::make_unique<DistanceField>(std::move(field.value()));
  m->likelihood_ = std::make_unique<FieldLikelihood>(*m->field_, options.likelihood);
  m->walls_ = map.walls();
  m->paper_options_ = options.paper;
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
  return static_cast<double>(coverage_->samples_at(p).x.size()) * paper_options_.sample_spacing;
}

void SensorModelImpl::coverage_all(std::span<const Pose2> poses, std::span<double> out,
                                   const Executor& executor) {
  if (!ensure_coverage_model()) {
    std::fill(out.begin(), out.end(), 0.0);
    return;
  }
  if (!coverage_grid_ready_ && scan_) {
    coverage_->set_grid(paper_ ? paper_->grid() : LocalGrid::build(*scan_, grid_options_));
    coverage_grid_ready_ = true;
  }
  (void)executor;
  for (size_t i = 0; i < poses.size(); ++i) {
    out[i] = coverage_->mean_along(coverage_->samples_at(poses[i].translation()), poses[i]);
  }
}

void SensorModelImpl::score_all(std::span<const Pose2> poses, std::span<double> out,
                                const Executor& executor) {
  if (paper_) {
    paper_->score_all(poses, out, executor);
    return;
  }
  likelihood_->score_all(prepared_, poses, out, executor);
}

}  // namespace lineloc

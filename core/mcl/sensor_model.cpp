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
  return m;
}

void SensorModelImpl::prepare(const OmniScan& scan, const ScanSamples& samples) {
  (void)scan;
  prepared_ = likelihood_->prepare(samples);
}

void SensorModelImpl::score_all(std::span<const Pose2> poses, std::span<double> out,
                                const Executor& executor) const {
  likelihood_->score_all(prepared_, poses, out, executor);
}

}  // namespace lineloc

#include "tools/localizer_setup.hpp"

#include "core/mcl/localizer_options_yaml.hpp"

namespace lineloc::tools {

void LocalizerFlags::add_to(CLI::App& cmd) {
  cmd.add_option("--config", config, "YAML file whose `localization:` section overrides the defaults")
      ->check(CLI::ExistingFile);
  cmd.add_option("--seed", seed, "random seed of the filter (same seed, same result)");
  cmd.add_option("--particles", particles, "particles placed at the start (localization.initial_particles)")
      ->check(CLI::Range(10, 1000000));
  cmd.add_option("--sensor-model", sensor_model, "likelihood_field (default) or paper")
      ->check(CLI::IsMember({"likelihood_field", "paper"}));
  cmd.add_flag("--no-classifier", no_classifier,
               "ignore the scans' building probabilities: every point counts (the paper's ablation)");
}

Result<LocalizerOptions> localizer_options(const LocalizerFlags& flags) {
  LocalizerOptions o;
  if (!flags.config.empty()) {
    auto loaded = load_localizer_options(flags.config);
    if (!loaded.ok()) return loaded.error();
    o = loaded.value();
  }
  if (flags.particles) {
    o.initial_particles = *flags.particles;
    o.kld.max_particles = std::max(o.kld.max_particles, *flags.particles);
    o.kld.min_particles = std::min(o.kld.min_particles, *flags.particles);
  }
  if (flags.sensor_model == "paper") o.sensor_model = SensorModel::kPaper;
  if (flags.sensor_model == "likelihood_field") o.sensor_model = SensorModel::kLikelihoodField;
  if (flags.no_classifier) o.samples.use_building = false;
  if (Status s = validate(o); !s.ok()) return s.error();
  return o;
}

const Executor& tools_executor() {
  static const OpenCvExecutor kExecutor(64);
  return kExecutor;
}

}  // namespace lineloc::tools

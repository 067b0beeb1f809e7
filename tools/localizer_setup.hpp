// Building a Localizer from the command line's common options (config file, seed, particle count, ablations),
// shared by replay, demo and suite.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "core/common/executor.hpp"
#include "core/map/line_map.hpp"
#include "core/mcl/localizer.hpp"

namespace lineloc::tools {

struct LocalizerFlags {
  std::string config;  // YAML with a `localization:` section
  uint64_t seed = 1;
  std::optional<int> particles;  // overrides localization.initial_particles
  std::string sensor_model;      // "", "likelihood_field" or "paper"
  bool no_classifier = false;    // ignore the scans' building probabilities (the paper's ablation)

  void add_to(CLI::App& cmd);
};

Result<LocalizerOptions> localizer_options(const LocalizerFlags& flags);

// The executor the command-line tools use: OpenCV's pool (sized by cv::setNumThreads / OPENCV_THREADS).
const Executor& tools_executor();

}  // namespace lineloc::tools

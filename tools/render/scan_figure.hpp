// One picture per scan, like the paper's figures: the map around the robot, the walls visible from the
// estimate, the scan's building samples placed at the estimate, the particles, the estimate with its
// covariance, and the ground truth when known.
#pragma once

#include <filesystem>
#include <optional>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "core/mcl/localizer.hpp"

namespace lineloc::tools {

struct ScanFigureInput {
  const LineMap* map = nullptr;
  const Localizer* localizer = nullptr;
  const OmniScan* scan = nullptr;
  const CorrectionReport* report = nullptr;
  const std::vector<Segment>* visible = nullptr;  // optional: the walls visible from the estimate
  std::optional<Pose2> groundtruth;
  int index = 0;
  double view_radius = 45.0;  // metres around the estimate
};

Status render_scan_figure(const std::filesystem::path& path, const ScanFigureInput& input);

}  // namespace lineloc::tools

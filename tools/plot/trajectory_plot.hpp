// The figure `lineloc eval --plot` writes: ground truth and estimate in the map plane (metres, equal axes,
// start/end markers, a thin line from each estimate to its ground-truth pose) above the per-scan position
// error with the convergence threshold.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "core/common/result.hpp"
#include "core/eval/trajectory_eval.hpp"
#include "core/session/session.hpp"

namespace lineloc::tools {

cv::Mat render_trajectory_plot(const std::vector<StampedPose>& groundtruth, const TrajectoryEvalResult& eval,
                               const TrajectoryEvalOptions& options);

// Renders and writes the figure; the format follows the extension (PNG expected).
Status write_trajectory_plot(const std::filesystem::path& path, const std::vector<StampedPose>& groundtruth,
                             const TrajectoryEvalResult& eval, const TrajectoryEvalOptions& options);

}  // namespace lineloc::tools

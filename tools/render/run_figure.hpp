// The overview picture of a localization run: the map around the route, the true trajectory, the estimate
// at every scan (coloured by its error) and the final particle cloud.
#pragma once

#include <filesystem>
#include <vector>

#include "core/common/result.hpp"
#include "core/eval/trajectory_eval.hpp"
#include "core/map/line_map.hpp"
#include "core/mcl/particle_set.hpp"

namespace lineloc::tools {

Status render_run_figure(const std::filesystem::path& path, const LineMap& map,
                         const std::vector<StampedPose>& groundtruth, const TrajectoryEvalResult& eval,
                         const ParticleSet& final_particles, const std::string& title);

}  // namespace lineloc::tools

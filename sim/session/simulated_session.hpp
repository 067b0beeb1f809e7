// A whole simulated session: the true world, the run through it, the localizer's (erroneous) map and its
// initial pose, and the scans rendered on demand (they are the bulk of a session; they are generated one
// at a time while writing, never all held in memory).
#pragma once

#include <cstdint>
#include <optional>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "core/session/session.hpp"
#include "sim/session/sim_options.hpp"
#include "sim/world/ray_caster.hpp"

namespace lineloc::sim {

struct SimulatedSession {
  SimOptions options;
  World world;
  LineMap localizer_map;
  MapErrorReport map_errors;
  DrivenRun run;
  std::optional<InitialPose> initial_pose;
};

// World, map errors, route, odometry and initial pose; no scans yet. Each from its own seeded stream.
Result<SimulatedSession> plan_session(const LineMap& source_map, const SimOptions& options);

// Renders the scans of a planned session. Scan i draws its noise from stream ("scan/noise", i) and its
// classifier answers from ("scan/labels", i): any scan can be rendered alone, in any order.
class ScanRenderer {
 public:
  explicit ScanRenderer(const SimulatedSession& session);
  std::vector<SimulatedPoint> render(std::size_t scan) const;

 private:
  const SimulatedSession& session_;
  RayCaster caster_;
  ClassifierModel classifier_;
};

OmniScan to_omni_scan(double t, const std::vector<SimulatedPoint>& points);

}  // namespace lineloc::sim

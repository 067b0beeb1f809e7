#include "sim/session/simulated_session.hpp"

namespace lineloc::sim {

Result<SimulatedSession> plan_session(const LineMap& source_map, const SimOptions& options) {
  if (Status s = check_sim_options(options); !s) return s.error();
  SimulatedSession session;
  session.options = options;
  auto world = build_world(source_map, options.world, options.seed);
  if (!world) return world.error();
  session.world = std::move(*world);

  Rng map_rng = make_stream(options.seed, "map_errors");
  session.localizer_map = perturb_map(source_map, options.map_errors, map_rng, &session.map_errors);

  auto planner = RoutePlanner::create(session.world, options.route);
  if (!planner) return planner.error();
  auto run = drive_run(*planner, options.drive, options.seed);
  if (!run) return run.error();
  session.run = std::move(*run);

  if (!options.global) {
    // Roughly known start position, unknown orientation (the paper's setting).
    Rng rng = make_stream(options.seed, "initial_pose");
    InitialPose p;
    p.x = session.run.start.x + gaussian(rng, options.initial_sigma);
    p.y = session.run.start.y + gaussian(rng, options.initial_sigma);
    p.sigma_xy = options.initial_sigma;
    session.initial_pose = p;
  }
  return session;
}

ScanRenderer::ScanRenderer(const SimulatedSession& session)
    : session_(session),
      caster_(session.world),
      classifier_(session.options.classifier, session.world.trees.size(), session.options.seed) {}

std::vector<SimulatedPoint> ScanRenderer::render(std::size_t scan) const {
  Rng noise = make_stream(session_.options.seed, "scan/noise", scan);
  Rng labels = make_stream(session_.options.seed, "scan/labels", scan);
  return simulate_scan(caster_, session_.run.scans.at(scan).true_pose, session_.options.scan, classifier_,
                       noise, labels);
}

OmniScan to_omni_scan(double t, const std::vector<SimulatedPoint>& points) {
  OmniScan scan;
  scan.t = t;
  scan.points.reserve(points.size());
  for (const SimulatedPoint& p : points) scan.points.push_back(p.point);
  return scan;
}

}  // namespace lineloc::sim

#include "tools/render/run_figure.hpp"

#include "tools/render/canvas.hpp"

namespace lineloc::tools {

Status render_run_figure(const std::filesystem::path& path, const LineMap& map,
                         const std::vector<StampedPose>& groundtruth, const TrajectoryEvalResult& eval,
                         const ParticleSet& final_particles, const std::string& title) {
  Box2 view;
  for (const StampedPose& p : groundtruth) view.extend(p.pose.translation());
  for (const ScanError& e : eval.per_scan) view.extend(e.estimate.translation());
  Canvas canvas(view.inflated(30.0),
                Canvas::Options{.max_size_px = 1400, .margin_px = 40, .background = colours::kWhite});
  for (const MapPolygon& poly : map.polygons) {
    canvas.draw_polygon(poly.points, Colour{225, 225, 225}, Stroke{colours::kGrey, 1});
  }
  canvas.draw_segments(map.segments, Stroke{colours::kGrey, 1});
  const int stride = std::max(1, final_particles.size() / 3000);
  for (int i = 0; i < final_particles.size(); i += stride) {
    canvas.draw_point(final_particles.poses[i].translation(), colours::kBlue, 1.0);
  }
  std::vector<Vec2> truth;
  for (const StampedPose& p : groundtruth) truth.push_back(p.pose.translation());
  canvas.draw_polyline(truth, Stroke{colours::kGreen, 2});
  std::vector<Vec2> est;
  for (const ScanError& e : eval.per_scan) est.push_back(e.estimate.translation());
  canvas.draw_polyline(est, Stroke{colours::kRed, 1});
  for (const ScanError& e : eval.per_scan) {
    // Green below 0.5 m, orange below 1 m, red beyond: the accuracy a goal-reaching robot wants is 0.5 m.
    const Colour c = e.position_m < 0.5   ? colours::kGreen
                     : e.position_m < 1.0 ? colours::kOrange
                                          : colours::kRed;
    canvas.draw_pose(e.estimate, c, 10.0, 1);
  }
  if (!groundtruth.empty())
    canvas.draw_text(groundtruth.front().pose.translation(), "start", colours::kBlack);
  canvas.draw_text_px({12, 22}, title, colours::kBlack, 0.55);
  canvas.draw_scale_bar(Canvas::Corner::kBottomLeft);
  canvas.draw_legend({{"buildings (map)", colours::kGrey, Canvas::LegendItem::Symbol::kPatch},
                      {"ground truth", colours::kGreen, Canvas::LegendItem::Symbol::kLine},
                      {"estimate per scan", colours::kRed, Canvas::LegendItem::Symbol::kLine},
                      {"error < 0.5 m", colours::kGreen, Canvas::LegendItem::Symbol::kPoint},
                      {"error < 1 m", colours::kOrange, Canvas::LegendItem::Symbol::kPoint},
                      {"final particles", colours::kBlue, Canvas::LegendItem::Symbol::kPoint}},
                     Canvas::Corner::kTopRight);
  return canvas.save_png(path);
}

}  // namespace lineloc::tools

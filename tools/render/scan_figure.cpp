#include "tools/render/scan_figure.hpp"

#include <cstdio>

#include "core/likelihood/scan_samples.hpp"
#include "tools/render/canvas.hpp"

namespace lineloc::tools {

Status render_scan_figure(const std::filesystem::path& path, const ScanFigureInput& in) {
  const Estimate& est = in.report->estimate;
  const Vec2 centre = est.particles > 0 ? est.pose.translation()
                                        : (in.groundtruth ? in.groundtruth->translation() : Vec2::Zero());
  Box2 view;
  view.extend(centre);
  view = view.inflated(in.view_radius);
  Canvas canvas(view, Canvas::Options{.max_size_px = 900, .margin_px = 30, .background = colours::kWhite});
  for (const MapPolygon& poly : in.map->polygons) {
    canvas.draw_polygon(poly.points, Colour{235, 235, 235}, Stroke{colours::kGrey, 1});
  }
  canvas.draw_segments(in.map->segments, Stroke{colours::kGrey, 1});
  if (in.visible) canvas.draw_segments(*in.visible, Stroke{colours::kBlack, 2});

  // Particles (a bounded subset so huge global sets stay legible).
  const ParticleSet& ps = in.localizer->particles();
  const int stride = std::max(1, ps.size() / 4000);
  for (int i = 0; i < ps.size(); i += stride)
    canvas.draw_point(ps.poses[i].translation(), colours::kBlue, 1.0);

  // Building samples placed by the estimate: what the sensor model matched against the map.
  if (est.particles > 0) {
    const ScanSamples samples = make_scan_samples(*in.scan, in.localizer->options().samples);
    for (const ScanSample& s : samples.samples) {
      const Vec2 w = est.pose.apply(Vec2(s.x, s.y));
      const int shade = static_cast<int>(255 * (1.0 - s.weight));
      canvas.draw_point(w, Colour{static_cast<double>(shade), static_cast<double>(shade), 255}, 1.5);
    }
    canvas.draw_covariance(est.pose.translation(), est.covariance.topLeftCorner<2, 2>(), 2.0,
                           Stroke{colours::kRed, 1});
    canvas.draw_pose(est.pose, colours::kRed);
  }
  if (in.groundtruth) canvas.draw_pose(*in.groundtruth, colours::kGreen);

  char title[200];
  std::snprintf(title, sizeof(title), "scan %d  particles %d  neff %.0f  %s", in.index, est.particles,
                est.neff, est.converged ? "converged" : "not converged");
  canvas.draw_text_px({10, 20}, title, colours::kBlack, 0.5);
  if (in.groundtruth && est.particles > 0) {
    std::snprintf(title, sizeof(title), "error %.2f m  %.1f deg",
                  (est.pose.translation() - in.groundtruth->translation()).norm(),
                  rad2deg(std::abs(wrap_angle(est.pose.theta - in.groundtruth->theta))));
    canvas.draw_text_px({10, 40}, title, colours::kBlack, 0.5);
  }
  canvas.draw_scale_bar(Canvas::Corner::kBottomLeft);
  canvas.draw_legend({{"map", colours::kGrey, Canvas::LegendItem::Symbol::kPatch},
                      {"visible walls", colours::kBlack, Canvas::LegendItem::Symbol::kLine},
                      {"particles", colours::kBlue, Canvas::LegendItem::Symbol::kPoint},
                      {"scan (building)", colours::kRed, Canvas::LegendItem::Symbol::kPoint},
                      {"estimate", colours::kRed, Canvas::LegendItem::Symbol::kLine},
                      {"ground truth", colours::kGreen, Canvas::LegendItem::Symbol::kLine}},
                     Canvas::Corner::kTopRight);
  return canvas.save_png(path);
}

}  // namespace lineloc::tools

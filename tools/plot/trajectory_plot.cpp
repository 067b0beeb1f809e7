#include "tools/plot/trajectory_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tools/plot/plot_axes.hpp"

namespace lineloc::tools {
namespace {

// BGR.
const cv::Scalar kGroundTruth(40, 140, 40);
const cv::Scalar kEstimate(200, 90, 20);
const cv::Scalar kLink(190, 190, 190);
const cv::Scalar kThreshold(60, 60, 200);
const cv::Scalar kConverged(0, 140, 230);

constexpr int kWidth = 1000;
constexpr int kMapHeight = 860;
constexpr int kErrorHeight = 300;

void draw_start_end(cv::Mat& img, const PlotAxes& axes, const cv::Point2d& start, const cv::Point2d& end,
                    const cv::Scalar& colour) {
  cv::circle(img, axes.pixel(start.x, start.y), 6, colour, cv::FILLED, cv::LINE_AA);
  const cv::Point e = axes.pixel(end.x, end.y);
  cv::rectangle(img, e - cv::Point(6, 6), e + cv::Point(6, 6), colour, cv::FILLED);
}

void draw_map_panel(cv::Mat& img, cv::Rect area, const std::vector<StampedPose>& groundtruth,
                    const TrajectoryEvalResult& eval) {
  std::vector<cv::Point2d> gt, est;
  for (const StampedPose& p : groundtruth) gt.emplace_back(p.pose.x, p.pose.y);
  for (const ScanError& e : eval.per_scan) est.emplace_back(e.estimate.x, e.estimate.y);
  double x0 = gt[0].x, x1 = x0, y0 = gt[0].y, y1 = y0;
  for (const auto* set : {&gt, &est}) {
    for (const cv::Point2d& p : *set) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  }
  const double margin = 0.05 * std::max({x1 - x0, y1 - y0, 1.0});
  const PlotAxes axes = PlotAxes::equal_aspect(area, x0 - margin, x1 + margin, y0 - margin, y1 + margin);
  axes.draw_frame(img, "x [m]", "y [m]");

  cv::Mat roi = img(area);
  for (const ScanError& e : eval.per_scan) {  // which ground-truth pose each estimate was compared with
    cv::line(roi, axes.pixel(e.estimate.x, e.estimate.y) - area.tl(),
             axes.pixel(e.groundtruth.x, e.groundtruth.y) - area.tl(), kLink, 1, cv::LINE_AA);
  }
  axes.draw_polyline(img, gt, kGroundTruth, 2);
  axes.draw_polyline(img, est, kEstimate, 2);
  for (const cv::Point2d& p : est)
    cv::circle(img, axes.pixel(p.x, p.y), 2, kEstimate, cv::FILLED, cv::LINE_AA);
  draw_start_end(img, axes, gt.front(), gt.back(), kGroundTruth);
  draw_start_end(img, axes, est.front(), est.back(), kEstimate);

  draw_legend(img, area.tl() + cv::Point(10, 10),
              {{"ground truth", kGroundTruth, LegendEntry::Symbol::kLine},
               {"estimate (one dot per scan)", kEstimate, LegendEntry::Symbol::kLine},
               {"start", cv::Scalar::all(90), LegendEntry::Symbol::kCircle},
               {"end", cv::Scalar::all(90), LegendEntry::Symbol::kSquare},
               {"estimate -> ground truth", kLink, LegendEntry::Symbol::kLine}});
}

void draw_error_panel(cv::Mat& img, cv::Rect area, const TrajectoryEvalResult& eval,
                      const TrajectoryEvalOptions& options) {
  const int n = static_cast<int>(eval.per_scan.size());
  double top = options.converged_position_m;
  for (const ScanError& e : eval.per_scan) top = std::max(top, e.position_m);
  const PlotAxes axes(area, 0, std::max(1, n - 1), 0, 1.1 * top);
  axes.draw_frame(img, "scan", "position error [m]");

  std::vector<cv::Point2d> err;
  for (int i = 0; i < n; ++i) err.emplace_back(i, eval.per_scan[i].position_m);
  draw_dashed_line(img, axes.pixel(0, options.converged_position_m),
                   axes.pixel(std::max(1, n - 1), options.converged_position_m), kThreshold, 1);
  std::vector<LegendEntry> legend{{"position error", kEstimate, LegendEntry::Symbol::kLine},
                                  {"convergence threshold", kThreshold, LegendEntry::Symbol::kDashed}};
  if (eval.converged_at >= 0) {
    draw_dashed_line(img, axes.pixel(eval.converged_at, 0), axes.pixel(eval.converged_at, 1.1 * top),
                     kConverged, 2);
    legend.push_back({"converged (scan " + std::to_string(eval.converged_at) + ")", kConverged,
                      LegendEntry::Symbol::kDashed});
  }
  axes.draw_polyline(img, err, kEstimate, 2);
  draw_legend(img, {area.x + area.width - 230, area.y + 10}, legend);
}

}  // namespace

cv::Mat render_trajectory_plot(const std::vector<StampedPose>& groundtruth, const TrajectoryEvalResult& eval,
                               const TrajectoryEvalOptions& options) {
  cv::Mat img(kMapHeight + kErrorHeight + 60, kWidth, CV_8UC3, cv::Scalar::all(255));
  char title[200];
  std::snprintf(title, sizeof(title), "%zu scans   ATE RMSE %.3f m   max %.3f m   yaw RMSE %.2f deg",
                eval.per_scan.size(), eval.all.ate_rmse_m, eval.all.max_m, eval.all.yaw_rmse_deg);
  draw_text(img, title, {90, 28}, 0.6);
  if (groundtruth.empty() || eval.per_scan.empty()) return img;
  draw_map_panel(img, cv::Rect(90, 45, kWidth - 120, kMapHeight - 95), groundtruth, eval);
  draw_error_panel(img, cv::Rect(90, kMapHeight + 10, kWidth - 120, kErrorHeight - 40), eval, options);
  return img;
}

Status write_trajectory_plot(const std::filesystem::path& path, const std::vector<StampedPose>& groundtruth,
                             const TrajectoryEvalResult& eval, const TrajectoryEvalOptions& options) {
  const cv::Mat img = render_trajectory_plot(groundtruth, eval, options);
  try {
    if (!cv::imwrite(path.string(), img)) return Error{path.string() + ": cannot write the plot"};
  } catch (const cv::Exception& e) {  // e.g. an extension OpenCV has no encoder for
    return Error{path.string() + ": cannot write the plot: " + e.msg};
  }
  return ok_status();
}

}  // namespace lineloc::tools

// Fitting the measured disparity of each image column with straight lines before reprojection.
//
// Why: at 640x480 (f ~ 491 px, B = 0.24 m) a facade 25 m away has 4.7 px of disparity, and 0.25 px of
// matching noise puts its points in a band 2.6 m deep (sigma 1.3 m). But a plane's disparity is an affine
// function of the rectified pixel (d = a u + b v + c), so along one column a facade's disparity is a
// straight line in v: fitting a line to the hundred-odd pixels of a facade column leaves a fraction of one
// pixel's noise. Where the line does not fit (a tree, the kink where a wall meets the ground, the edge of
// a building in front of another), the run is split at its worst pixel and each part tried again; parts
// too short to fit keep their measured disparities.
#pragma once

#include <opencv2/core.hpp>

#include "core/common/result.hpp"

namespace lineloc {

struct ColumnFitOptions {
  bool enabled = true;
  // A run of one column ends where a disparity differs from the median of the run's last three by more
  // than this (an occlusion edge), or at a gap of more than max_gap_px invalid pixels.
  double max_jump_px = 1.0;
  int max_gap_px = 2;
  int min_run_px = 12;  // shorter runs are left as measured
  // A line fits a run when the RMS of its residuals is at most this and no residual exceeds three times
  // it; the matcher's noise is about 0.2-0.25 px on rendered facades.
  double max_rms_px = 0.4;
  // Neighbouring pixels' disparities share most of their matching window and cost paths, so n pixels carry
  // about n / correlation_px independent measurements: the fitted disparity's sigma is
  // sigma_d sqrt(correlation_px (1/n + (v - mean v)^2 / Svv)), and never below min_sigma_factor sigma_d.
  double correlation_px = 5.0;
  double min_sigma_factor = 0.2;
  // With the view's geometry known, a line is kept only if its points rise at least 1 m per max_slant
  // metres they run horizontally: a column of a vertical wall does (it runs sideways only by the small
  // lean of an off-centre column in a tilted view, times the wall's obliquity), while a ramp along the
  // ray (the ground, a roof, disparity bleeding into the sky) does not, and fitted would become a
  // confident streak.
  double max_slant = 1.0;
};

// The rectified view's pinhole and which way is up in it, for the slant test.
struct ColumnGeometry {
  double f = 0, cx = 0, cy = 0, baseline = 0;
  cv::Vec3d up{0, -1, 0};  // unit vector: the base frame's up in the rectified camera frame
};

Status validate(const ColumnFitOptions& options);

// `measured` is CV_32FC1 (invalid pixels non-finite or <= 0). Writes `fitted` (a copy of measured where
// every fitted run carries its line's values) and `sigma_factor` (CV_32FC1 of the same size: the fitted
// disparity's sigma over the measured one's, 1 where a pixel kept its measurement). Only every stride-th
// column is fitted (the columns reprojection reads); the others are copied. With options.enabled false,
// fitted is measured and sigma_factor is 1.
// `geometry`, when given, enables the slant test.
Status fit_disparity_columns(const cv::Mat& measured, const ColumnFitOptions& options, int stride,
                             cv::Mat& fitted, cv::Mat& sigma_factor,
                             const ColumnGeometry* geometry = nullptr);

}  // namespace lineloc

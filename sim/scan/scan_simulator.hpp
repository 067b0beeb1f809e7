// Simulated omnidirectional stereo scans: the Bumblebee XB3 on the pan-tilt head takes six views (pan 0, 60,
// ..., 300 deg, tilt +20 deg); each view casts rays on a jittered, subsampled pixel grid into the true world
// and turns the hits into stereo points with disparity noise, dropouts and mismatches, each labelled by the
// classifier model. Points are in the robot base frame at the true pose.
#pragma once

#include <vector>

#include "core/scan/omni_scan.hpp"
#include "sim/common/random_streams.hpp"
#include "sim/scan/classifier_model.hpp"
#include "sim/world/ray_caster.hpp"

namespace lineloc::sim {

struct CameraModel {
  int width = 1280;  // XB3 Format7 mode 3, wide pair (DESIGN.md §3)
  int height = 960;
  double focal_px = 983.0;
  double cx = 643.6;
  double cy = 493.4;
  double baseline = 0.24;  // metres
};

struct StereoOptions {
  double sigma_d = 0.25;         // disparity noise, pixels (range sigma = Z^2 sigma_d / (f B))
  double max_depth = 40.0;       // metres along the optical axis; farther measurements are discarded
  double max_disparity = 128.0;  // pixels searched; nearer surfaces give no point
  double dropout = 0.1;          // fraction of rays on a surface that give no match (texture, occlusion)
  double outlier_rate = 0.01;    // fraction of rays given a random disparity (mismatches, also on sky)
};

struct ScanOptions {
  CameraModel camera;
  StereoOptions stereo;
  int rays = 20000;          // over all views
  double head_height = 1.2;  // metres, camera above the ground
  double tilt_deg = 20.0;
  std::vector<double> pans_deg{0, 60, 120, 180, 240, 300};
};

// A point before it is written, with what it really is (for tests and statistics).
struct SimulatedPoint {
  ScanPoint point;
  Surface truth = Surface::kSky;  // kSky for outliers that lie on nothing
  int object = -1;
};

// Draws ray jitter, dropouts and noise from `noise` and the classifier's answers from `labels`: the two
// streams are separate so that the classifier never changes the geometry.
std::vector<SimulatedPoint> simulate_scan(const RayCaster& world, const Pose2& true_pose,
                                          const ScanOptions& options, const ClassifierModel& classifier,
                                          Rng& noise, Rng& labels);

Status check_scan_options(const ScanOptions& options);

}  // namespace lineloc::sim

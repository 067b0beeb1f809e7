// The per-scan preprocessing shared by the sensor models: an OmniScan reduced to weighted 2D samples in the
// robot frame. Ground and overhead points are cut by a height band, points are merged on a 2D voxel grid
// (many stereo points on one wall column are one piece of evidence in a 2D map), and each sample carries its
// horizontal range and, when the points carry one, their depth sigma, so that far, noisier points get a
// wider error model.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/result.hpp"
#include "core/scan/omni_scan.hpp"

namespace lineloc {

struct ShapeWeightOptions {
  double radius = 1.0;                 // metres: neighbourhood of each sample; 0 disables the weighting
  double wall_thickness = 0.1;         // metres: spread across a near wall (voxel size, facade relief)
  double range_noise_per_m2 = 0.0011;  // metres per metre^2 of range: XB3 depth error at 0.25 px disparity
  double tolerance = 0.15;             // metres of excess thickness at which the weight falls to exp(-1/2)
  int min_neighbours = 4;              // fewer neighbours than this: an isolated sample, weight unchanged
};

struct ScanSampleOptions {
  double min_height = 0.5;    // metres above the base frame's ground; below is ground
  double max_height = 40.0;   // metres; above is noise / overhangs
  double min_range = 1.0;     // metres (horizontal); closer points are the robot itself or noise
  double max_range = 40.0;    // metres (horizontal)
  double voxel = 0.25;        // metres; 2D merge cell
  double min_building = 0.5;  // samples the classifier calls more likely not building are dropped
  int max_samples = 1500;     // keep at most this many (deterministic stride over the voxel order)
  bool use_building = true;   // false: every point counts as building (the paper's "no classifier" ablation)
  // A wall whose depth sigma exceeds the voxel smears over a band about sqrt(2 pi) sigma deep, so it fills
  // that many more voxels per metre of wall than a sharp one and would outvote it by noise alone. true:
  // each sample's weight is scaled by voxel / max(voxel, sqrt(2 pi) sigma), so a metre of wall is worth
  // about the same whatever its range; sigma is the sample's range_sigma, else shape.range_noise_per_m2 r^2.
  bool spread_weighting = true;
  ShapeWeightOptions shape;  // walls are lines, crowns are blobs (shape_weighting.hpp)
};

struct ScanSample {
  float x = 0;  // robot frame, metres
  float y = 0;
  float weight = 1;  // mean building probability of the voxel's points
  float range = 0;   // horizontal distance from the robot, metres
  // RMS depth sigma of the voxel's points (ScanPoint::range_sigma), metres; 0 when any point lacks one:
  // the sensor models then fall back to their range formula (point scans read from PLY files).
  float range_sigma = 0;
  float spread = 1;  // the spread_weighting factor already in `weight` (1 when off)
};

struct ScanSamples {
  std::vector<ScanSample> samples;
  double total_weight = 0;
  int points_in = 0;       // points in the scan
  int points_in_band = 0;  // after the height and range cuts
};

Status validate(const ScanSampleOptions& options);
ScanSamples make_scan_samples(const OmniScan& scan, const ScanSampleOptions& options);
// The factor spread_weighting applies to a sample with depth sigma `sigma` (metres), in (0, 1].
double spread_weight(double sigma, double voxel);

}  // namespace lineloc

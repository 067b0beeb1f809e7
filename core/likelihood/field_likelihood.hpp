// The point-based likelihood field (the default sensor model, DESIGN.md §4): each building sample is scored
// by its distance to the nearest map wall under a Gaussian whose width grows with range like stereo depth
// error, sigma = max(min_sigma, sigma_Z) + map_sigma, mixed with a uniform floor so that trees,
// missing buildings and map errors of a few metres cost a bounded amount instead of vetoing a pose; samples
// deep inside a building cost a bounded penalty more (the camera does not see through walls), and so do
// the cells of free space the scan's rays cross where a pose lays them deep inside a building.
// A scan's score for a pose is the weight-averaged log-likelihood per sample (see MclOptions::evidence for
// how that becomes a particle weight). sigma_Z is the sample's own depth sigma when its points carry one
// (the image path: measured at the rectified f and B of the views), else the range formula
// Z^2 sigma_d / (f B) with the options below (point scans, whose PLYs carry no sigma).
#pragma once

#include <span>
#include <vector>

#include "core/common/executor.hpp"
#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/likelihood/building_balance.hpp"
#include "core/likelihood/distance_field.hpp"
#include "core/likelihood/scan_samples.hpp"

namespace lineloc {

struct FieldLikelihoodOptions {
  double sigma_disparity_px = 0.25;  // stereo matching error
  double focal_px = 983.0;           // XB3 wide pair
  double baseline_m = 0.24;
  double min_sigma = 0.3;  // metres: floor of the range error
  double map_sigma = 0.3;  // metres added for map drawing error
  double floor = 0.05;     // uniform mixture weight: the likelihood of a sample that matches no wall
  // How the range error and map_sigma combine: false adds them (sigma = max(min_sigma, sigma_Z) +
  // map_sigma), true adds them in quadrature as independent errors do (sqrt(max(min_sigma, sigma_Z)^2 +
  // map_sigma^2)): then a far wall's samples are less blurred against a near wall's, so one badly drawn
  // building beside the robot does not outweigh the well drawn ones farther off.
  bool quadrature_sigma = false;
  BuildingBalanceOptions building_balance;  // applied by the localizer at its predicted estimate
  // Negative evidence: a sample that lands deep inside a building (DistanceField::deep_inside) costs this
  // many nats more than the floor. The camera does not see through walls, so a pose that puts the scan's
  // points inside buildings is wrong, whatever walls its other points happen to touch. Bounded, because a
  // badly drawn building can put a true wall a couple of metres inside the drawn one.
  double inside_penalty = 3.0;
  // How the inside penalty applies. false: every sample deep inside loses inside_penalty nats, near a wall
  // or not. true: only the uniform floor is penalized (the likelihood is floor * exp(-inside_penalty) +
  // (1 - floor) * g), so a sample inside a building keeps its Gaussian: behind a far wall, range noise puts
  // half of a wall's true samples inside the building, and a whole penalty on those pulls the pose towards
  // the wall (a sideways jump of 0.7 m at 35 m, BENCHMARKS.md session 26). Samples far from any wall (g ~ 0)
  // cost the same in both forms: the camera does not see through walls, but range noise is not seeing.
  bool inside_floor_only = false;
  // Whether recovery's and the start's searches, and recovery's comparisons of challengers with the track,
  // use inside_floor_only too. false: they keep the whole penalty, which also tells a far place apart from
  // the truth by samples it lays inside buildings near a wall the ray could not have reached.
  bool search_inside_floor_only = false;
  // Negative evidence along the rays: the camera saw free space from the robot to each sample, so a pose
  // that lays a ray through a building is wrong even when the sample itself lands in the street beyond
  // (the inside penalty above sees only where a ray ends). Each free cell the scan's rays cross (robot
  // frame, free_cell metres, stopping free_clearance or three depth sigmas short of the sample) costs this
  // many nats when it lands deep inside a building: the cost grows with the building area the scan claims
  // to see through. Cells deep inside need more than a metre of error (DistanceField::inside_margin), so a
  // building drawn a couple of metres off costs a little along its edge. 0 turns it off.
  double see_through_penalty = 1.0;
  double free_cell = 1.0;       // metres
  double free_clearance = 1.5;  // metres short of the sample, at least
  double free_ratio = 0.5;      // at most this many free cells per sample (the cost of a pose grows by it)
  // Negative evidence of the other kind: map wall that the pose says should be in view but that the scan
  // does not show. Each metre of the wall visible from the pose (hidden-line removal, within the paper
  // model's range, checked every unseen_wall_spacing) with no scan sample within unseen_wall_seen_radius
  // costs this much per sample (SeenMask). The points alone cannot tell where along a lone wall the robot
  // stands: sliding the pose along it keeps every point on the wall, and only the wall the slid pose would
  // see beyond the points' end says it is wrong. Walls hidden by trees are charged too, at every pose
  // alike nearby, so it is kept small. Applied by the localizer's sensor model (it needs the visibility
  // cache), not by score(). 0 turns it off. On by default since session 15 (BENCHMARKS.md: tracking 16 of
  // 20 within 3 scans against 15, kidnap better too); it replaces recovery.unconfirmed_wall_cost.
  double unseen_wall_cost = 0.01;
  double unseen_wall_spacing = 0.25;      // metres between the visible-wall samples it checks
  double unseen_wall_seen_radius = 0.75;  // metres: a wall sample this close to a scan sample is confirmed
};

Status validate(const FieldLikelihoodOptions& options);

// A scan prepared for repeated scoring: flat arrays and a per-sample offset into a log-likelihood table
// indexed by quantized distance, so scoring a pose is one transform, one byte load and one float load per
// sample.
// The free cells of see_through_penalty are appended after the samples, with a table row of their own (0,
// or -see_through_penalty deep inside); `samples` counts the samples before them.
struct PreparedScan {
  std::vector<float> x, y, weight;
  std::vector<int> lut_offset;
  std::vector<float> lut;       // bins x 256 log-likelihoods
  double inv_total_weight = 0;  // of the samples: a free cell costs, it does not dilute
  int samples = 0;
  int size() const { return static_cast<int>(x.size()); }
};

// Several scans prepared in their own robot frames, as one scan in a common frame: frames[i] is scan i's
// robot pose in that frame (the odometry between them). Samples and free cells are moved rigidly, each
// keeps its own table row, and the score stays the weight-averaged log-likelihood per sample over all of
// them. A pose then has to fit every scan at once, as the odometry places them: one scan that sees one or
// two walls fits hundreds of places, a stitched stretch of route fits few.
PreparedScan merge_prepared(std::span<const PreparedScan> parts, std::span<const Pose2> frames);

class FieldLikelihood {
 public:
  FieldLikelihood(const DistanceField& field, const FieldLikelihoodOptions& options);

  // min_sigma_override > 0 widens every sample's sigma to at least that (coarse search and annealing).
  PreparedScan prepare(const ScanSamples& samples, double min_sigma_override = 0) const;

  // Weight-averaged log-likelihood per sample of the scan at `pose` (<= 0; 0 = every sample on a wall).
  double score(const PreparedScan& scan, const Pose2& pose) const;
  void score_all(const PreparedScan& scan, std::span<const Pose2> poses, std::span<double> out,
                 const Executor& executor) const;

  const DistanceField& field() const { return field_; }
  double sigma_for_range(double range) const;
  // A range error (metres) combined with map_sigma as quadrature_sigma says.
  double combine_sigma(double range_sigma) const;
  // The Gaussian's width for one sample: its own range_sigma when known, else sigma_for_range.
  double sigma_for_sample(const ScanSample& sample) const;
  // One sample's log-likelihood from its Gaussian term g = exp(-d^2 / 2 sigma^2), and whether it lies deep
  // inside a building (the floor, the inside penalty and its form applied).
  double log_likelihood(double gaussian, bool inside) const;

 private:
  void append_free_cells(const ScanSamples& samples, PreparedScan& scan) const;

  const DistanceField& field_;
  FieldLikelihoodOptions options_;
};

}  // namespace lineloc

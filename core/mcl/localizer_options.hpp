// Every option of the localizer in one struct, validated in one place (DESIGN.md §6: options structs built
// by one function from the configuration; tests build them inline).
#pragma once

#include <string>

#include "core/common/result.hpp"
#include "core/likelihood/distance_field.hpp"
#include "core/likelihood/field_likelihood.hpp"
#include "core/likelihood/paper_likelihood.hpp"
#include "core/likelihood/scan_samples.hpp"
#include "core/mcl/estimate.hpp"
#include "core/mcl/global_search.hpp"
#include "core/mcl/map_correction.hpp"
#include "core/mcl/mode_floor.hpp"
#include "core/mcl/motion_model.hpp"
#include "core/mcl/odometry_calibration.hpp"
#include "core/mcl/odometry_scale.hpp"
#include "core/mcl/resampling.hpp"
#include "core/scan/local_grid.hpp"

namespace lineloc {

enum class SensorModel {
  kLikelihoodField,  // default: point-based field with range-dependent sigma (DESIGN.md §4)
  kPaper,            // the paper's: mean smoothed local-grid value along the visible map lines
};

struct TemperingOptions {
  // A scan's samples are not independent (one shifted building moves hundreds together), so its
  // log-likelihood is counted as this many independent samples: the weight of a particle changes by
  // exp(evidence * mean log-likelihood per sample). Higher is sharper and more brittle; lower is flatter.
  double evidence = 30.0;
  // When one scan's evidence would collapse the particles (ESS below stage_ess * N), it is applied in
  // stages, each followed by resampling and a Metropolis move (resample-move annealing), at most max_stages.
  double stage_ess = 0.5;
  int max_stages = 6;
  double move_max_xy = 1.0;  // metres: largest move proposal sigma
  double move_min_xy = 0.05;
  double move_max_theta_deg = 4.0;
  double move_min_theta_deg = 0.3;
  // Moves respect the motion model (core/mcl/motion_prior.hpp): a particle that came by the odometry from
  // its pose at the last correction moves under that prior times the tempered likelihood, with proposals
  // no wider than the prior. Particles without one (the start's search, injected ones) move under the
  // likelihood alone. false: every particle moves under the likelihood alone (sessions 1-22).
  bool move_prior = true;
  double resample_ess = 0.5;  // after a scan, resample when ESS < resample_ess * N...
  double shrink_below = 0.5;  // ...or when the KLD bound asks for fewer than shrink_below * N particles
};

struct RecoveryOptions {
  // Augmented MCL: short- and long-term averages of the scan fit; when the short one drops below the long
  // one, a share of the particles (1 - fast/slow) is replaced by global-search candidates.
  bool enabled = true;
  double alpha_slow = 0.1;
  double alpha_fast = 0.6;
  double min_inject = 0.25;  // below this share nothing is injected (normal scan-to-scan variation)
  double max_inject = 0.5;
  // Injected candidates start this many nats behind the tracked particles: the prior odds against a
  // kidnap, and the bias of picking the best few of millions of poses, which on a scan that sees little
  // always finds some far place that fits a little better than the truth. A real kidnap costs the tracked
  // particles far more than this within one or two scans.
  double inject_log_penalty = 12.0;
  // Inject only when the best candidate's fit (mean log-likelihood per sample) beats the best tracked
  // particle's by this much.
  double min_gain = 0.5;
  double min_coverage_gain = 0.0;  // ...and confirm its visible walls at least this much better
  // A poor fit is evidence of a kidnap only where the map says what should have been seen: where the tracked
  // estimate sees less than this many metres of wall (open ground, a missing building), a scan of trees
  // fits nothing anywhere nearby and recovery would only trade the track for a random far place.
  double min_visible_wall = 15.0;
  // Challengers are ranked by their fit gain minus this much per metre of the map wall they should see
  // that the scan does not confirm ((1 - coverage) * visible metres, in the fit's units: log-likelihood
  // per sample). A scan that sees little fits a few hundred places about equally well; what tells the
  // true place from a block that fits any few walls is the negative evidence: there the map has 80-150 m
  // of wall in view and the scan confirms a tenth of it. Counted in metres, not as a share, so that a place
  // that sees almost nothing does not score as perfectly confirmed. 0 ranks by the fit alone, the default
  // since likelihood.unseen_wall_cost charges every score for the same metres (counting both would charge
  // them twice); 0.01 with unseen_wall_cost 0 is the ranking of sessions 12-14.
  double unconfirmed_wall_cost = 0.0;
  int inject_centres = 20;    // injected particles are spread around at most this many confirmed places
  int challengers = 200;      // at most this many nominated places carried to the next scan
  int challenger_jitter = 8;  // jittered copies of each scored at the confirming scan (odometry error)
  // Scans after the nominating one at which a challenger must beat the tracked fit again (each followed on
  // its own, ranked by its gain summed over these scans; the best inject_centres are injected): the best of
  // a few hundred noisy places wins one scan by selection alone far more often than it wins several. A
  // tracked robot that sees a poor scan (image-path depth noise at 25 m, a turn into a street of
  // trees) is not traded for a far place that fit one or two scans by chance. Four: on the campus suite, two
  // let a far place that fitted a stretch of clutter for three scans take over (seed 3, scan 38), while
  // a real kidnap still re-converges 4-10 scans after it.
  int confirmations = 4;
  // Every this many scans without a search, recovery searches anyway, converged or not (0: never): a filter
  // that locked onto a wrong place from the start (a heading flip in a street that looks the same both
  // ways) never sees its fit drop, so the fit averages alone would never call for help. An audit searches
  // within near_radius of the estimate only (the whole-map search costs seconds); its nominees still have
  // to win the confirming scans.
  int audit_every = 5;
  // Besides the whole map, recovery searches this far around the tracked estimate on a finer grid: a robot
  // that is lost is far more often lost nearby (a kidnap of tens of metres, a heading flip, a drift along
  // a street) than anywhere, and the coarse whole-map grid rarely puts a candidate close enough to the
  // true place for the fine likelihood to rank it first. 0 = the whole-map search only.
  double near_radius = 100.0;
  // Searches score the last this many scans at once, each placed where the odometry since puts it (1: the
  // current scan alone). A scan that sees one or two small buildings fits hundreds of places on a campus,
  // and the true one was often not among a single scan's nominees (kidnap and global sessions whose search
  // never found the truth); three scans 5 m apart see more walls, and the tracked particles are compared on
  // the same stitched cloud. After a drop of the fit (a kidnap?) the older scans do not belong with the new
  // ones, so the search waits until this many scans have been taken since the drop. The stitched scans
  // count as that many confirmations less (at least one is still needed).
  int stitch_scans = 3;
  // A jump of the inject share by this much from one scan to the next, while the window fills or
  // challengers are being confirmed, starts the window again and forgets the challengers nominated before
  // it: a false alarm just before a kidnap had put a scan from before the kidnap into the search after it
  // (kidnap seed 5: 0.26 at scan 16, 0.31 at 19, 0.56 at the kidnap at 20).
  double restart_share_rise = 0.15;
  // A start without an initial pose has nothing to say the first search was right: its first this many
  // audits search the whole map too (stitched), not only near the estimate.
  int global_audits = 3;
  GlobalSearchOptions near_search{
      .position_step = 1.0, .heading_step_deg = 3.0, .sigma = 1.5, .max_samples = 160, .top_k = 3000};
};

struct LocalizerOptions {
  SensorModel sensor_model = SensorModel::kLikelihoodField;
  DistanceFieldOptions field;
  FieldLikelihoodOptions likelihood;
  ScanSampleOptions samples;
  LocalGridOptions local_grid;  // the paper model's grid
  PaperLikelihoodOptions paper;
  MotionNoise motion;
  OdometryCalibrationOptions odometry_calibration;  // systematic heading error learnt online
  OdometryScaleOptions odometry_scale;              // systematic distance scale error learnt online
  CalibrationTrustOptions calibration_trust;        // which estimates both calibrations learn from
  ModeFloorOptions mode_floor;                      // minority modes keep particles through resampling
  MapCorrectionOptions map_correction;              // badly drawn buildings' offsets learnt online
  KldOptions kld;
  TemperingOptions tempering;
  RecoveryOptions recovery;
  EstimateOptions estimate;
  int initial_particles = 20000;
  // Search when the start is known roughly (radius = local_search_sigmas * sigma_xy) and when it is not.
  GlobalSearchOptions local_search{
      .position_step = 0.5, .heading_step_deg = 2.0, .sigma = 1.0, .max_samples = 200, .top_k = 4000};
  double local_search_sigmas = 2.5;
  GlobalSearchOptions global_search{
      .position_step = 2.0, .heading_step_deg = 5.0, .sigma = 2.0, .max_samples = 120, .top_k = 6000};
  double inside_penalty = 20.0;  // log-weight cost of a particle deep inside a building
};

// Checks ranges and consistency; the error names the option's key path as in the YAML configuration.
Status validate(const LocalizerOptions& options);

}  // namespace lineloc

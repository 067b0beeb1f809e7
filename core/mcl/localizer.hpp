// Monte Carlo localization against a line map: odometry prediction, a tempered (annealed when needed)
// correction with the configured sensor model, KLD-adaptive resampling, and augmented-MCL recovery that
// injects global-search candidates. Seeded and deterministic for a given executor-independent input.
//
// Thread context: not thread-safe; one owner calls predict/correct. Data-parallel scoring goes through the
// injected Executor.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <random>

#include "core/common/executor.hpp"
#include "core/common/result.hpp"
#include "core/likelihood/building_balance.hpp"
#include "core/map/line_map.hpp"
#include "core/mcl/estimate.hpp"
#include "core/mcl/localizer_options.hpp"
#include "core/mcl/map_correction.hpp"
#include "core/mcl/motion_prior.hpp"
#include "core/mcl/odometry_calibration.hpp"
#include "core/mcl/particle_set.hpp"
#include "core/mcl/scan_history.hpp"
#include "core/scan/omni_scan.hpp"
#include "core/session/session.hpp"

namespace lineloc {

class SensorModelImpl;

struct CorrectionReport {
  int samples = 0;                 // scan samples used after preprocessing
  int stages = 0;                  // annealing stages this scan needed (1 = plain update)
  int searched = 0;                // candidates a (global or local) search produced, 0 when none ran
  int injected = 0;                // particles replaced by recovery
  double fit = 0;                  // weighted mean log-likelihood per sample before the update
  double fit_best = 0;             // the best particle's log-likelihood per sample before the update
  double inject_share = 0;         // 1 - w_fast / w_slow
  double challenger_gain = 0;      // best challenger's fit minus the tracked fit, when recovery tested them
  size_t challengers = 0;          // places nominated by this scan's search, to be confirmed at the next scan
  double coverage_tracked = 0;     // share of the estimate's visible walls the scan confirms (when tested)
  double coverage_challenger = 0;  // the best challenger's
  double odometry_drift = 0;       // the odometry calibration's heading drift after this scan, rad/m
  double odometry_turn_scale = 0;  // ...and its turn scale error
  double odometry_scale = 0;       // the distance scale calibration's error (true = (1 + s) x odometry)
  double visible_wall = std::nan("");  // metres of map wall the estimate sees (NaN: recovery not considered)
  int buildings_moved = 0;             // localization.map_correction: buildings moved so far (0 when off)
  Estimate estimate;
};

class Localizer {
 public:
  static Result<std::unique_ptr<Localizer>> create(const LineMap& map, const LocalizerOptions& options,
                                                   uint64_t seed, const Executor& executor);
  ~Localizer();

  // Starts over around a rough pose (orientation uniform when absent) or over the whole map. The particles
  // are placed at the next scan by a search over that region (the start is a region, not a sample).
  void reset(const std::optional<InitialPose>& initial);
  void predict(const Pose2& odometry_delta);
  CorrectionReport correct(const OmniScan& scan);

  Estimate estimate() const;
  const ParticleSet& particles() const { return particles_; }
  // Places recovery nominated and is confirming, best first (empty when none are pending).
  const ParticleSet& challengers() const { return challengers_; }
  const LocalizerOptions& options() const { return options_; }
  const DistanceField& field() const;
  // The map the likelihood field currently holds (map_correction's moves applied); null when it is off.
  const MapCorrection* map_correction() const { return map_correction_ ? &*map_correction_ : nullptr; }

 private:
  Localizer(const LocalizerOptions& options, uint64_t seed, const Executor& executor);
  void seed_from_search(const ScanSamples& samples, CorrectionReport& report);
  // Where recover() may search for new challengers when none are pending or all of them lost.
  enum class SearchScope { kNone, kNearEstimate, kNearAndWholeMap };
  void recover(const ScanSamples& samples, double share, SearchScope scope, CorrectionReport& report);
  // The kept scans (recovery.stitch_scans) as one prepared cloud in the current robot frame, each scan's
  // sigma widened to at least `min_sigma` and to what the odometry since it may have misplaced it by; with
  // max_samples_per_scan > 0 each scan is first reduced to that many (search_samples).
  PreparedScan stitched_cloud(double min_sigma, int max_samples_per_scan) const;
  // Like score(), over a stitched cloud: the fit, the unseen-wall charge (the current scan's) and the
  // inside-building penalty.
  void score_cloud(const PreparedScan& cloud, const ParticleSet& set, std::vector<double>& out);
  // inside_penalty, per sample, off the scores of the poses that stand deep inside a building.
  void charge_inside(const ParticleSet& set, std::vector<double>& out) const;
  // Coverage (SensorModelImpl::coverage_all) of each pose into `out`; returns the tracked estimate's.
  double coverage_beside_track(const std::vector<Pose2>& poses, std::vector<double>& out);
  // Per pose: the ranking penalty of the visible map wall the scan does not confirm, given its coverage.
  std::vector<double> unconfirmed_wall_penalty(const std::vector<Pose2>& poses,
                                               const std::vector<double>& cov);
  // Replaces `share` of the particles with particles around the centres, each weighted by its total.
  void inject_around(const std::vector<Pose2>& centres, const std::vector<double>& totals, double share,
                     CorrectionReport& report);
  void score(const ScanSamples& samples, const ParticleSet& set, std::vector<double>& out);
  int tempered_update(const ScanSamples& samples, std::vector<double>& ll);
  void resample(int count);
  void move_step(const ScanSamples& samples, std::vector<double>& ll, double beta);

  LocalizerOptions options_;
  std::mt19937_64 rng_;
  const Executor& executor_;
  std::unique_ptr<SensorModelImpl> model_;
  std::optional<BuildingBalance> balance_;       // likelihood.building_balance, when enabled
  std::optional<MapCorrection> map_correction_;  // localization.map_correction, when enabled
  // Teaches map_correction_ from a trusted scan and moves the field's buildings it moved.
  void learn_map(const ScanSamples& samples, const CorrectionReport& report, bool seeded);
  void rebuild_field(const std::vector<Box2>& moved);  // where map_correction_ moved buildings
  ParticleSet particles_;
  // Per particle: its pose at the last correction, when it came from there by the motion model (none for
  // the start's and injected particles); with prior_, what the moves respect (tempering.move_prior).
  std::vector<std::optional<Pose2>> anchors_;
  MotionPrior prior_;
  void anchor_particles();                   // after a correction: every particle's pose is its anchor
  std::optional<InitialPose> pending_init_;  // region of the next search
  bool needs_init_ = true;
  bool ever_converged_ = false;
  bool last_converged_ = false;
  double w_slow_ = 0, w_fast_ = 0;
  // Places a global search found to fit the last scan clearly better than the tracked particles, moved
  // along with the odometry since; they become particles only if they win the next `confirmations` scans.
  ParticleSet challengers_;
  std::vector<double> challenger_score_;  // per challenger: its fit gain over the track, summed over scans
  int challenger_wins_ = 0;               // scans the current challengers have won since their nomination
  int scans_since_search_ = 0;            // corrections since the last search (start or recovery)
  OdometryCalibration calibration_;       // odometry heading error, learnt from the estimates
  OdometryScaleCalibration scale_;        // odometry distance scale error, likewise
  ScanHistory history_;                   // the last recovery.stitch_scans scans
  // A drop of the fit was seen and the search waits until stitch_scans scans have been taken since.
  bool drop_pending_ = false;
  double drop_share_ = 0;
  double last_share_ = 0;       // the inject share at the last scan: a jump from it is a new drop
  int global_audits_left_ = 0;  // whole-map audits still due after a start without an initial pose
};

}  // namespace lineloc

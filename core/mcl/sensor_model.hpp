// The sensor model behind the localizer: owns the map's precomputed fields and scores particle poses
// against the current scan with the configured model (likelihood field by default, the paper's visible-line
// score as the fidelity/ablation option).
#pragma once

#include <memory>
#include <span>

#include "core/common/executor.hpp"
#include "core/likelihood/field_likelihood.hpp"
#include "core/likelihood/paper_likelihood.hpp"
#include "core/likelihood/seen_mask.hpp"
#include "core/map/line_map.hpp"
#include "core/mcl/localizer_options.hpp"
#include "core/scan/omni_scan.hpp"

namespace lineloc {

class SensorModelImpl {
 public:
  static Result<std::unique_ptr<SensorModelImpl>> create(const LineMap& map, const LocalizerOptions& options);

  // Prepares the current scan; score_all then scores poses against it.
  void prepare(const OmniScan& scan, const ScanSamples& samples);
  void score_all(std::span<const Pose2> poses, std::span<double> out, const Executor& executor);
  // How much of the map walls visible from each pose the current scan's local grid confirms (the paper's
  // mean along the visible lines, in grid units). Negative evidence for recovery: a far place that fits
  // the points but whose own nearby walls returned nothing scores low. Built on first use.
  void coverage_all(std::span<const Pose2> poses, std::span<double> out, const Executor& executor);
  // Metres of map wall visible from p within the paper model's range: how much a scan taken there can
  // confirm or contradict.
  double visible_wall_metres(const Vec2& p);
  // likelihood.unseen_wall_cost: the visible map wall each pose leaves unconfirmed by the current scan,
  // charged to its score (score_all does it; a stitched cloud's scores take it from here).
  void charge_unseen_wall(std::span<const Pose2> poses, std::span<double> out, const Executor& executor);

  const DistanceField& field() const { return *field_; }
  // Recomputes the likelihood field over `region` from `map` (localization.map_correction moved some of
  // its buildings there). The paper model, the unseen-wall charge and the coverage check keep the map
  // they were built from: they weigh whole walls, which a metre's offset hardly changes.
  void rebuild_field(const LineMap& map, const Box2& region) { field_->rebuild_region(map, region); }
  const FieldLikelihood& likelihood() const { return *likelihood_; }
  // The likelihood searches and recovery's comparisons use: likelihood() unless that charges the inside
  // penalty to the floor only and searches are to keep the whole penalty
  // (likelihood.search_inside_floor_only).
  const FieldLikelihood& search_likelihood() const {
    return search_likelihood_ ? *search_likelihood_ : *likelihood_;
  }
  bool separate_search_likelihood() const { return search_likelihood_ != nullptr; }
  // The paper model's state (null with the likelihood field): its local grid of the current scan.
  const PaperLikelihood* paper() const { return paper_.get(); }

 private:
  SensorModelImpl() = default;
  bool ensure_coverage_model();
  bool ensure_coverage_grid();
  SensorModel model_ = SensorModel::kLikelihoodField;
  std::unique_ptr<DistanceField> field_;
  std::unique_ptr<FieldLikelihood> likelihood_;
  std::unique_ptr<FieldLikelihood> search_likelihood_;  // null: searches use likelihood_
  std::unique_ptr<PaperLikelihood> paper_;              // only with SensorModel::kPaper
  LocalGridOptions grid_options_;
  PaperLikelihoodOptions paper_options_;
  FieldLikelihoodOptions field_options_;
  SeenMask seen_;                            // where the current scan has samples (unseen_wall_cost)
  std::unique_ptr<PaperLikelihood> unseen_;  // the visible sets the unseen-wall charge checks
  PreparedScan prepared_;
  std::vector<Segment> walls_;                 // for the coverage model, built on first use
  std::unique_ptr<PaperLikelihood> coverage_;  // the paper model used as a coverage check
  const OmniScan* scan_ = nullptr;             // the scan being corrected (valid during correct())
  bool coverage_grid_ready_ = false;
};

}  // namespace lineloc

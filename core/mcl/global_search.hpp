// Correlative search of one scan over a region of the map: the best of every position on a grid (outside
// buildings) times every heading, scored with a widened likelihood field. Branch and bound over blocks of
// positions finds exactly the candidates the exhaustive search would, at a fraction of its cost. Its best
// candidates are the sensor-driven proposal that seeds the filter when the start is unknown or only roughly
// known, and that augmented MCL injects when the robot was kidnapped (Mixture MCL; Thrun et al. 2001).
// Sampling particles uniformly instead would need millions on a campus-sized map.
#pragma once

#include <optional>
#include <vector>

#include "core/common/executor.hpp"
#include "core/common/result.hpp"
#include "core/likelihood/field_likelihood.hpp"

namespace lineloc {

struct GlobalSearchOptions {
  double position_step = 1.0;     // metres between candidate positions
  double heading_step_deg = 3.0;  // degrees between candidate headings
  double sigma = 1.5;     // metres: minimum sample sigma while searching (wide basin on a coarse grid)
  int max_samples = 200;  // scan samples used (a stride over the prepared scan)
  int top_k = 4000;       // candidates returned, best first
};

Status validate(const GlobalSearchOptions& options);

struct SearchRegion {
  Box2 box;                    // candidate positions lie in this box...
  std::optional<Vec2> centre;  // ...and, when set, within `radius` of centre
  double radius = 0;
};

struct Candidate {
  Pose2 pose;
  double score = 0;  // mean log-likelihood per sample under the widened field
};

std::vector<Candidate> global_search(const FieldLikelihood& likelihood, const ScanSamples& scan,
                                     const SearchRegion& region, const GlobalSearchOptions& options,
                                     const Executor& executor);
// The same over a scan already prepared (widened to options.sigma by the caller): several scans stitched
// by odometry (merge_prepared), each reduced with search_samples first.
std::vector<Candidate> global_search(const FieldLikelihood& likelihood, const PreparedScan& prepared,
                                     const SearchRegion& region, const GlobalSearchOptions& options,
                                     const Executor& executor);

// Every pose scored: the reference the branch-and-bound search must equal (tests, benchmarks).
std::vector<Candidate> global_search_exhaustive(const FieldLikelihood& likelihood,
                                                const PreparedScan& prepared, const SearchRegion& region,
                                                const GlobalSearchOptions& options, const Executor& executor);

// The samples a search scores: at most max_samples of the most building-like, in their angular order.
ScanSamples search_samples(const ScanSamples& scan, int max_samples);

}  // namespace lineloc

#include "core/mcl/mode_floor.hpp"

#include <algorithm>
#include <cmath>

#include "core/mcl/estimate.hpp"
#include "core/mcl/resampling.hpp"

namespace lineloc {

Status validate(const ModeFloorOptions& o) {
  if (o.floor < 0 || o.floor > 10000) return Error{"mode_floor.floor must be in [0,10000]"};
  if (!(o.min_share > 0 && o.min_share < 1)) return Error{"mode_floor.min_share must be in (0,1)"};
  if (o.max_modes < 1) return Error{"mode_floor.max_modes must be at least 1"};
  if (!(o.cell > 0)) return Error{"mode_floor.cell must be positive"};
  return ok_status();
}

namespace {

// Low-variance draws of `count` among `members` under `weights` (not necessarily normalized over them).
void draw_from(const std::vector<int>& members, const std::vector<double>& weights, int count,
               std::mt19937_64& rng, std::vector<int>& out) {
  std::vector<double> w(members.size());
  double total = 0;
  for (size_t i = 0; i < members.size(); ++i) total += w[i] = weights[members[i]];
  if (total <= 0 || count <= 0) return;
  for (double& x : w) x /= total;
  for (int k : low_variance_indices(w, count, rng)) out.push_back(members[k]);
}

Resampled plain(const std::vector<double>& weights, int count, std::mt19937_64& rng) {
  Resampled r;
  r.indices = low_variance_indices(weights, count, rng);
  r.log_weights.assign(r.indices.size(), 0.0);
  return r;
}

}  // namespace

Resampled resample_keeping_modes(const ParticleSet& particles, const std::vector<double>& weights, int count,
                                 const ModeFloorOptions& o, std::mt19937_64& rng) {
  if (o.floor <= 0 || particles.size() == 0) return plain(weights, count, rng);
  struct Mode {
    std::vector<int> members;
    double share = 0;
  };
  std::vector<Mode> modes;
  for (std::vector<int>& members : cluster_by_cells(particles, o.cell)) {
    double share = 0;
    for (int i : members) share += weights[i];
    modes.push_back({std::move(members), share});
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.share > b.share; });
  // A mode is floored when plain resampling would give it fewer than `floor` particles.
  std::vector<const Mode*> floored;
  std::vector<double> rest_weights = weights;
  double floored_share = 0;
  for (size_t m = 0; m < modes.size() && m < static_cast<size_t>(o.max_modes); ++m) {
    const Mode& mode = modes[m];
    if (mode.share < o.min_share || mode.share * count >= o.floor) continue;
    // Floored modes never take more than half the particles: the best ones keep the rest.
    if (2 * o.floor * static_cast<int>(floored.size() + 1) > count) break;
    floored.push_back(&mode);
    floored_share += mode.share;
    for (int i : mode.members) rest_weights[i] = 0;
  }
  if (floored.empty()) return plain(weights, count, rng);
  // The rest keep their particles in proportion, each worth (1 - floored_share) / rest_count of the
  // weight; a floored mode's `floor` particles are each worth share / floor.
  Resampled r;
  const double rest_share = 1.0 - floored_share;
  const int rest_count = count - o.floor * static_cast<int>(floored.size());
  double rest_total = 0;
  for (double w : rest_weights) rest_total += w;
  if (rest_count > 0 && rest_total > 0) {
    for (double& w : rest_weights) w /= rest_total;
    r.indices = low_variance_indices(rest_weights, rest_count, rng);
    r.log_weights.assign(r.indices.size(), std::log(rest_share / rest_count));
  }
  for (const Mode* mode : floored) {
    const size_t before = r.indices.size();
    draw_from(mode->members, weights, o.floor, rng, r.indices);
    r.log_weights.resize(r.indices.size(),
                         std::log(mode->share / static_cast<double>(r.indices.size() - before)));
  }
  return r;
}

}  // namespace lineloc

#include "core/likelihood/building_balance.hpp"

#include <cmath>
#include <unordered_map>
#include <utility>

namespace lineloc {

Status validate(const BuildingBalanceOptions& o) {
  if (!(o.building_sigma > 0 && o.building_sigma <= 10)) {
    return Error{"likelihood.building_balance.building_sigma must be in (0, 10] metres"};
  }
  if (!(o.match_distance > 0 && o.match_distance <= 20)) {
    return Error{"likelihood.building_balance.match_distance must be in (0, 20] metres"};
  }
  return ok_status();
}

Result<BuildingBalance> BuildingBalance::build(const LineMap& map, const BuildingBalanceOptions& options) {
  if (Status s = validate(options); !s.ok()) return s.error();
  BuildingBalance b;
  b.options_ = options;
  // Each free segment is a building of its own (numbered by its wall index), then the polygons follow.
  const std::vector<std::uint32_t> polygon_of = map.wall_polygons();
  const auto free_segments = static_cast<std::uint32_t>(map.segments.size());
  b.owner_.reserve(polygon_of.size());
  for (std::size_t w = 0; w < polygon_of.size(); ++w) {
    b.owner_.push_back(polygon_of[w] == LineMap::kFreeWall ? static_cast<std::uint32_t>(w)
                                                           : free_segments + polygon_of[w]);
  }
  auto index = SegmentIndex::build(map.walls());
  if (!index.ok()) return index.error();
  b.index_ = std::move(*index);
  return b;
}

int BuildingBalance::apply(ScanSamples& samples, const Pose2& pose,
                           const std::function<double(const ScanSample&)>& sigma_of) const {
  if (!options_.enabled || samples.samples.empty()) return 0;
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> building(samples.samples.size(), kNone);
  struct Tally {
    double information = 0;  // sum of weight / sigma^2
    double weight = 0;
  };
  std::unordered_map<std::uint32_t, Tally> tally;
  std::vector<IndexedSegment> near;
  for (std::size_t i = 0; i < samples.samples.size(); ++i) {
    const ScanSample& s = samples.samples[i];
    const Vec2 p = pose.apply({s.x, s.y});
    index_.segments_near(p, options_.match_distance, near);
    double best = options_.match_distance;
    for (const IndexedSegment& seg : near) {
      const double d = std::sqrt(squared_distance(seg.segment, p));
      if (d <= best) {
        best = d;
        building[i] = owner_[seg.id];
      }
    }
    if (building[i] == kNone) continue;
    const double sigma = sigma_of(s);
    Tally& t = tally[building[i]];
    t.information += s.weight / (sigma * sigma);
    t.weight += s.weight;
  }
  if (tally.empty()) return 0;
  const double b2 = options_.building_sigma * options_.building_sigma;
  double before = 0, after = 0;
  std::unordered_map<std::uint32_t, double> scale;
  for (const auto& [id, t] : tally) {
    const double c = 1.0 / (1.0 + t.information * b2);
    scale[id] = c;
    before += t.weight;
    after += c * t.weight;
  }
  const double renormalize = after > 0 ? before / after : 1.0;
  for (std::size_t i = 0; i < samples.samples.size(); ++i) {
    if (building[i] == kNone) continue;
    samples.samples[i].weight =
        static_cast<float>(samples.samples[i].weight * scale[building[i]] * renormalize);
  }
  return static_cast<int>(tally.size());
}

}  // namespace lineloc

// Visibility (40 m range) and SegmentIndex queries from random street positions on the campus map and on
// Monaco (~23k buildings; target: a visibility query costs at most 2x the campus one). The campus is
// config/maps/campus.yaml, or the campus OSM file in ../shared/data when that map is not there yet.
// Skips a map whose file is absent. Run with --benchmark_repetitions=5 for medians.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "core/map/map_import.hpp"
#include "core/map/map_yaml.hpp"
#include "core/map/segment_index.hpp"
#include "core/visibility/visibility.hpp"
#include "core/visibility/visibility_cache.hpp"

namespace {

using namespace lineloc;

constexpr double kRange = 40.0;
constexpr int kPositions = 2000;

struct BenchMap {
  std::vector<Segment> walls;
  SegmentIndex index;
  std::vector<Vec2> streets;  // query positions: outside every building, some wall within 20 m
  std::string error;
};

// Even-odd test along +x through the index: an odd number of wall crossings means inside a building.
bool inside_building(const SegmentIndex& index, const Box2& extent, const Vec2& p,
                     std::vector<std::uint32_t>& ids) {
  Box2 ray;
  ray.extend(p);
  ray.extend(Vec2(extent.max.x() + 1, p.y()));
  index.ids_in_box(ray, ids);
  int crossings = 0;
  for (std::uint32_t id : ids) {
    const Segment& s = index.segment(id);
    if ((s.a.y() > p.y()) != (s.b.y() > p.y()) &&
        p.x() < s.a.x() + (p.y() - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y()))
      ++crossings;
  }
  return crossings % 2 == 1;
}

BenchMap make_bench_map(Result<LineMap> loaded) {
  BenchMap m;
  if (!loaded) {
    m.error = loaded.error().message;
    return m;
  }
  m.walls = loaded->walls();
  Result<SegmentIndex> index = SegmentIndex::build(m.walls);
  if (!index) {
    m.error = index.error().message;
    return m;
  }
  m.index = std::move(index).value();
  const Box2 extent = loaded->extent();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(extent.min.x(), extent.max.x()),
      uy(extent.min.y(), extent.max.y());
  std::vector<std::uint32_t> ids;
  while (static_cast<int>(m.streets.size()) < kPositions) {
    const Vec2 p(ux(rng), uy(rng));
    m.index.ids_near(p, 20, ids);
    if (!ids.empty() && !inside_building(m.index, extent, p, ids)) m.streets.push_back(p);
  }
  return m;
}

const BenchMap& campus() {
  static const BenchMap map = [] {
    const std::filesystem::path yaml = std::filesystem::path(LINELOC_CONFIG_DIR) / "maps" / "campus.yaml";
    const std::filesystem::path osm =
        std::filesystem::path(LINELOC_SHARED_DATA) / "osm" / "unmsm_campus_lima.osm";
    if (std::filesystem::exists(yaml)) return make_bench_map(load_map(yaml));
    if (!std::filesystem::exists(osm)) return make_bench_map(Error{"no campus map: " + yaml.string()});
    Result<ImportedMap> imported = import_map(osm);
    return make_bench_map(imported ? Result<LineMap>(std::move(imported->map))
                                   : Result<LineMap>(imported.error()));
  }();
  return map;
}

const BenchMap& monaco() {
  static const BenchMap map = [] {
    const std::filesystem::path pbf = std::filesystem::path(LINELOC_SHARED_DATA) / "osm" / "monaco.osm.pbf";
    if (!std::filesystem::exists(pbf)) return make_bench_map(Error{"shared data absent: " + pbf.string()});
    Result<ImportedMap> imported = import_map(pbf);
    return make_bench_map(imported ? Result<LineMap>(std::move(imported->map))
                                   : Result<LineMap>(imported.error()));
  }();
  return map;
}

const BenchMap* usable(benchmark::State& state, const BenchMap& map) {
  if (!map.error.empty()) {
    state.SkipWithError(map.error.c_str());
    return nullptr;
  }
  return &map;
}

void visibility_query(benchmark::State& state, const BenchMap& which) {
  const BenchMap* m = usable(state, which);
  if (!m) return;
  VisibilityWorkspace workspace;
  std::vector<VisiblePiece> out;
  std::vector<std::uint32_t> ids;
  std::size_t i = 0, pieces = 0, in_range = 0, queries = 0;
  for (auto _ : state) {
    const Vec2& p = m->streets[i++ % m->streets.size()];
    visible_segments(m->index, m->walls, p, kRange, workspace, out);
    benchmark::DoNotOptimize(out.data());
    pieces += out.size();
    ++queries;
  }
  for (const Vec2& p : m->streets) {
    m->index.ids_near(p, kRange, ids);
    in_range += ids.size();
  }
  state.counters["walls"] = static_cast<double>(m->walls.size());
  state.counters["in_range"] = static_cast<double>(in_range) / m->streets.size();
  state.counters["visible_pieces"] = static_cast<double>(pieces) / std::max<std::size_t>(queries, 1);
}

void index_near(benchmark::State& state, const BenchMap& which) {
  const BenchMap* m = usable(state, which);
  if (!m) return;
  std::vector<std::uint32_t> ids;
  std::size_t i = 0, found = 0, queries = 0;
  for (auto _ : state) {
    m->index.ids_near(m->streets[i++ % m->streets.size()], kRange, ids);
    benchmark::DoNotOptimize(ids.data());
    found += ids.size();
    ++queries;
  }
  state.counters["found"] = static_cast<double>(found) / std::max<std::size_t>(queries, 1);
}

void index_box(benchmark::State& state, const BenchMap& which) {
  const BenchMap* m = usable(state, which);
  if (!m) return;
  std::vector<std::uint32_t> ids;
  std::size_t i = 0, found = 0, queries = 0;
  for (auto _ : state) {
    Box2 box;
    box.extend(m->streets[i++ % m->streets.size()]);
    m->index.ids_in_box(box.inflated(10), ids);  // 20 m x 20 m
    benchmark::DoNotOptimize(ids.data());
    found += ids.size();
    ++queries;
  }
  state.counters["found"] = static_cast<double>(found) / std::max<std::size_t>(queries, 1);
}

void index_ray(benchmark::State& state, const BenchMap& which) {
  const BenchMap* m = usable(state, which);
  if (!m) return;
  std::size_t i = 0;
  for (auto _ : state) {
    const double angle = 0.7 * static_cast<double>(i);
    benchmark::DoNotOptimize(
        m->index.first_hit(m->streets[i++ % m->streets.size()], {std::cos(angle), std::sin(angle)}, kRange));
  }
}

void index_build(benchmark::State& state, const BenchMap& which) {
  const BenchMap* m = usable(state, which);
  if (!m) return;
  for (auto _ : state) benchmark::DoNotOptimize(SegmentIndex::build(m->walls));
  state.counters["crossings"] = 0;
  std::size_t crossings = 0;
  for (std::uint32_t id = 0; id < m->index.size(); ++id) crossings += m->index.crossings(id).size();
  state.counters["crossings"] = static_cast<double>(crossings) / 2;
  state.counters["MB"] = static_cast<double>(m->index.memory_bytes()) / 1e6;
}

// A particle cloud: 1000 positions within 2 m of a street point, queried over and over.
void cached_cloud(benchmark::State& state, const BenchMap& which) {
  const BenchMap* m = usable(state, which);
  if (!m) return;
  Result<VisibilityCache> cache = VisibilityCache::create(m->index, kRange);
  if (!cache) {
    state.SkipWithError(cache.error().message.c_str());
    return;
  }
  std::mt19937 rng(1);
  std::normal_distribution<double> jitter(0, 1.0);
  std::vector<Vec2> cloud;
  for (int k = 0; k < 1000; ++k) cloud.push_back(m->streets[0] + Vec2(jitter(rng), jitter(rng)));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cache->visible_from(cloud[i++ % cloud.size()]).data());
  const VisibilityCacheStats& s = cache->stats();
  state.counters["hit_rate"] =
      static_cast<double>(s.hits) / std::max<std::uint64_t>(1, s.hits + s.misses + s.bypasses);
}

void BM_VisibilityCampus(benchmark::State& s) { visibility_query(s, campus()); }
void BM_VisibilityMonaco(benchmark::State& s) { visibility_query(s, monaco()); }
void BM_IndexNear40mCampus(benchmark::State& s) { index_near(s, campus()); }
void BM_IndexNear40mMonaco(benchmark::State& s) { index_near(s, monaco()); }
void BM_IndexBox20mCampus(benchmark::State& s) { index_box(s, campus()); }
void BM_IndexBox20mMonaco(benchmark::State& s) { index_box(s, monaco()); }
void BM_IndexRay40mCampus(benchmark::State& s) { index_ray(s, campus()); }
void BM_IndexRay40mMonaco(benchmark::State& s) { index_ray(s, monaco()); }
void BM_IndexBuildCampus(benchmark::State& s) { index_build(s, campus()); }
void BM_IndexBuildMonaco(benchmark::State& s) { index_build(s, monaco()); }
void BM_CachedCloudCampus(benchmark::State& s) { cached_cloud(s, campus()); }

}  // namespace

BENCHMARK(BM_VisibilityCampus)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VisibilityMonaco)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexNear40mCampus)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexNear40mMonaco)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexBox20mCampus)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexBox20mMonaco)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexRay40mCampus)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexRay40mMonaco)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IndexBuildCampus)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IndexBuildMonaco)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CachedCloudCampus)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();

// Map import throughput on the real OSM files: the campus (OSM XML, ~530 buildings) and Monaco (PBF,
// ~23k buildings; target <= 3 s). Skips when ../shared/data is absent. Also times loading the saved YAML.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/map/map_import.hpp"
#include "core/map/map_yaml.hpp"

namespace {

const std::filesystem::path kOsmDir = std::filesystem::path(LINELOC_SHARED_DATA) / "osm";

void import_file(benchmark::State& state, const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("shared data absent: " + path.string()).c_str());
    return;
  }
  int buildings = 0, rings = 0;
  for (auto _ : state) {
    lineloc::Result<lineloc::ImportedMap> imported = lineloc::import_map(path);
    if (!imported) {
      state.SkipWithError(imported.error().message.c_str());
      return;
    }
    buildings = imported->counts.buildings;
    rings = imported->counts.rings;
    benchmark::DoNotOptimize(imported->map.polygons.data());
  }
  state.counters["buildings"] = buildings;
  state.counters["rings"] = rings;
}

void BM_ImportCampusOsmXml(benchmark::State& state) { import_file(state, kOsmDir / "unmsm_campus_lima.osm"); }
void BM_ImportMonacoPbf(benchmark::State& state) { import_file(state, kOsmDir / "monaco.osm.pbf"); }

void BM_LoadMonacoYaml(benchmark::State& state) {
  const std::filesystem::path pbf = kOsmDir / "monaco.osm.pbf";
  if (!std::filesystem::exists(pbf)) {
    state.SkipWithError(("shared data absent: " + pbf.string()).c_str());
    return;
  }
  lineloc::Result<lineloc::ImportedMap> imported = lineloc::import_map(pbf);
  const std::filesystem::path yaml = std::filesystem::temp_directory_path() /
                                     ("lineloc_bench_monaco_" + std::to_string(::getpid()) + ".yaml");
  if (!imported || !lineloc::save_map(yaml, imported->map)) {
    state.SkipWithError("could not import and save Monaco");
    return;
  }
  for (auto _ : state) {
    lineloc::Result<lineloc::LineMap> map = lineloc::load_map(yaml);
    if (!map) state.SkipWithError(map.error().message.c_str());
    benchmark::DoNotOptimize(map);
  }
  std::filesystem::remove(yaml);
}

}  // namespace

BENCHMARK(BM_ImportCampusOsmXml)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ImportMonacoPbf)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LoadMonacoYaml)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();

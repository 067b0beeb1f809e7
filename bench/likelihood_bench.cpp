// Sensor-model and filter cost on the campus map with a simulated scan (seed 1, scan 0):
//  - BM_FieldLikelihood / BM_PaperLikelihood: one pose scored, reported per particle-sample
//    (target <= 3 ns per sample on one core);
//  - BM_Correction5000/10: one full correction of 5000 particles (target <= 20 ms on 2 cores) with the
//    default likelihood.unseen_wall_cost 0.01; /0: the same with that charge off;
//    BM_Correction5000LikelihoodOnlyMoves/10: the same with tempering.move_prior off;
//  - BM_GlobalSearch/exhaustive|branch_bound/N: one whole-map search (localization.global_search, N scan
//    samples: 120 for one scan, 180 for recovery's three stitched scans), every pose scored vs branch and
//    bound, which returns the same candidates.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "core/likelihood/field_likelihood.hpp"
#include "core/likelihood/paper_likelihood.hpp"
#include "core/map/map_yaml.hpp"
#include "core/mcl/global_search.hpp"
#include "core/mcl/localizer.hpp"
#include "sim/session/simulated_session.hpp"

namespace lineloc {
namespace {

struct Fixture {
  LineMap map;
  OmniScan scan;
  Pose2 truth;
  bool ok = false;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    auto map = load_map(std::string(LINELOC_CONFIG_DIR) + "/maps/campus.yaml");
    if (!map.ok()) return x;
    sim::SimOptions so;
    so.seed = 1;
    so.drive.scans = 2;
    auto session = sim::plan_session(*map, so);
    if (!session.ok()) return x;
    sim::ScanRenderer renderer(*session);
    x.scan = sim::to_omni_scan(0, renderer.render(0));
    x.truth = session->run.scans[0].true_pose;
    x.map = session->localizer_map;
    x.ok = true;
    return x;
  }();
  return f;
}

std::vector<Pose2> poses_around(const Pose2& c, int n) {
  std::vector<Pose2> out;
  for (int i = 0; i < n; ++i)
    out.push_back({c.x + 0.01 * (i % 50), c.y + 0.01 * (i / 50), c.theta + 1e-4 * i});
  return out;
}

void BM_FieldLikelihood(benchmark::State& state) {
  const Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("config/maps/campus.yaml not loadable");
  auto field = DistanceField::build(f.map, DistanceFieldOptions{});
  FieldLikelihood lik(*field, FieldLikelihoodOptions{});
  const PreparedScan scan = lik.prepare(make_scan_samples(f.scan, ScanSampleOptions{}));
  const std::vector<Pose2> poses = poses_around(f.truth, 1000);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lik.score(scan, poses[i++ % poses.size()]));
  }
  // A pose's cost covers its samples and the free cells of the see-through penalty; ns_per_sample charges
  // it all to the samples (the cost per particle-sample), ns_per_lookup spreads it over both.
  state.counters["samples"] = scan.samples;
  state.counters["free_cells"] = scan.size() - scan.samples;
  state.counters["ns_per_sample"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * scan.samples,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_lookup"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * scan.size(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FieldLikelihood);

void BM_PaperLikelihood(benchmark::State& state) {
  const Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("config/maps/campus.yaml not loadable");
  auto paper = PaperLikelihood::create(f.map.walls(), PaperLikelihoodOptions{});
  (*paper)->set_grid(LocalGrid::build(f.scan, LocalGridOptions{}));
  const VisibleSamples& samples = (*paper)->samples_at(f.truth.translation());
  const std::vector<Pose2> poses = poses_around(f.truth, 1000);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize((*paper)->mean_along(samples, poses[i++ % poses.size()]));
  }
  state.counters["samples"] = static_cast<double>(samples.x.size());
  state.counters["ns_per_sample"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(samples.x.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PaperLikelihood);

// Argument: likelihood.unseen_wall_cost in thousandths (10 = 0.01, the default; 0 = off), so the charge's
// cost is measured beside the plain correction in one run.
void run_correction_5000(benchmark::State& state, bool move_prior) {
  const Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("config/maps/campus.yaml not loadable");
  LocalizerOptions o;
  o.likelihood.unseen_wall_cost = 1e-3 * static_cast<double>(state.range(0));
  o.tempering.move_prior = move_prior;
  // The correction itself: without this, every fifth iteration ran recovery's audit (a 100 m search,
  // seconds), which since session 11 made the mean a measure of the audit, not of the correction.
  o.recovery.audit_every = 0;
  o.initial_particles = 5000;
  o.kld.min_particles = 5000;
  o.kld.max_particles = 5000;
  static const OpenCvExecutor executor(64);
  auto loc = Localizer::create(f.map, o, 1, executor);
  if (!loc.ok()) return state.SkipWithError(loc.error().message.c_str());
  (*loc)->reset(InitialPose{f.truth.x, f.truth.y, 1.0, f.truth.theta, 0.05});
  (void)(*loc)->correct(f.scan);  // places the particles
  double stages = 0, corrections = 0;
  for (auto _ : state) {
    (*loc)->predict(Pose2{0.0, 0.0, 0.0});
    const CorrectionReport report = (*loc)->correct(f.scan);
    benchmark::DoNotOptimize(report);
    stages += report.stages;
    ++corrections;
  }
  state.counters["stages"] = corrections > 0 ? stages / corrections : 0;  // scorings of the set: 1 + moves
  state.counters["particles"] = (*loc)->particles().size();
  state.counters["threads"] = cv::getNumThreads();
}
void BM_Correction5000(benchmark::State& state) { run_correction_5000(state, true); }
BENCHMARK(BM_Correction5000)->Arg(0)->Arg(10)->Unit(benchmark::kMillisecond);
// The same with moves under the likelihood alone (tempering.move_prior false): what the prior costs.
void BM_Correction5000LikelihoodOnlyMoves(benchmark::State& state) { run_correction_5000(state, false); }
BENCHMARK(BM_Correction5000LikelihoodOnlyMoves)->Arg(10)->Unit(benchmark::kMillisecond);

// Arguments: 0 = every pose scored, 1 = branch and bound; the scan samples searched.
void BM_GlobalSearch(benchmark::State& state) {
  const Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("config/maps/campus.yaml not loadable");
  auto field = DistanceField::build(f.map, DistanceFieldOptions{});
  const FieldLikelihood lik(*field, FieldLikelihoodOptions{});
  GlobalSearchOptions o = LocalizerOptions{}.global_search;
  o.max_samples = static_cast<int>(state.range(1));
  const PreparedScan prepared =
      lik.prepare(search_samples(make_scan_samples(f.scan, ScanSampleOptions{}), o.max_samples), o.sigma);
  const SearchRegion region{field->map_extent(), std::nullopt, 0};
  static const OpenCvExecutor executor(64);
  const bool exhaustive = state.range(0) == 0;
  double best = 0;
  for (auto _ : state) {
    const std::vector<Candidate> c = exhaustive ? global_search_exhaustive(lik, prepared, region, o, executor)
                                                : global_search(lik, prepared, region, o, executor);
    best = c.empty() ? 0 : c[0].score;
    benchmark::DoNotOptimize(best);
  }
  state.counters["samples"] = prepared.size();
  state.counters["best_score"] = best;
  state.counters["threads"] = cv::getNumThreads();
}
BENCHMARK(BM_GlobalSearch)
    ->ArgNames({"branch_bound", "samples"})
    ->ArgsProduct({{0, 1}, {120, 180}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace lineloc

BENCHMARK_MAIN();

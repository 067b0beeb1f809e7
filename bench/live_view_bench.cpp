// Protocol v1.1 live view costs, what the localization thread spends after a scan when a watcher asked
// (sampling the particles, building and rendering the local grid, encoding both lines) and what the server
// thread spends thinning and encoding for a client that asked for fewer samples. Synthetic inputs: a
// 20000-particle posterior, a 60000-point scan of walls around the robot.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "core/protocol/codec.hpp"
#include "core/protocol/grid_image.hpp"
#include "core/protocol/particle_samples.hpp"
#include "core/scan/local_grid.hpp"

namespace {

using namespace lineloc;

ParticleSet posterior(int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> xy(0, 0.5), th(0, 0.05), lw(0, 2);
  ParticleSet set;
  for (int i = 0; i < n; ++i) set.push_back({700 + xy(rng), -120 + xy(rng), 1.5 + th(rng)}, lw(rng));
  return set;
}

OmniScan walls(int points) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> along(-30, 30), height(0.5f, 12), side(0, 1);
  OmniScan scan;
  for (int i = 0; i < points; ++i) {
    const float a = along(rng), z = height(rng);
    const bool left = side(rng) < 0.5f;
    scan.points.push_back({a, left ? 8.0f : -6.0f, z, 0.9f, 0.0f});
  }
  return scan;
}

void BM_SampleParticles(benchmark::State& state) {
  const ParticleSet set = posterior(20000);
  for (auto _ : state)
    benchmark::DoNotOptimize(protocol::sample_particles(set, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_SampleParticles)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_EncodeParticles(benchmark::State& state) {
  const protocol::ParticlesMessage m =
      protocol::sample_particles(posterior(20000), static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string line = protocol::encode(m);
    bytes = line.size();
    benchmark::DoNotOptimize(line.data());
  }
  state.counters["line_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodeParticles)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_ThinAndEncode(benchmark::State& state) {  // server thread: a client that asked for 500 of 10000
  const protocol::ParticlesMessage m = protocol::sample_particles(posterior(20000), 10000);
  for (auto _ : state) benchmark::DoNotOptimize(protocol::encode(protocol::thin_particles(m, 500)));
}
BENCHMARK(BM_ThinAndEncode)->Unit(benchmark::kMicrosecond);

void BM_GridBuildRenderEncode(benchmark::State& state) {
  const OmniScan scan = walls(60000);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const LocalGrid grid = LocalGrid::build(scan, LocalGridOptions{});
    auto image = protocol::grid_image(grid);
    protocol::GridMessage g;
    g.width = image->pixels.cols;
    g.height = image->pixels.rows;
    g.png_base64 = std::move(image->png_base64);
    const std::string line = protocol::encode(g);
    bytes = line.size();
    benchmark::DoNotOptimize(line.data());
  }
  state.counters["line_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_GridBuildRenderEncode)->Unit(benchmark::kMillisecond);

void BM_GridRenderOnly(benchmark::State& state) {
  const LocalGrid grid = LocalGrid::build(walls(60000), LocalGridOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(protocol::grid_image(grid));
}
BENCHMARK(BM_GridRenderOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

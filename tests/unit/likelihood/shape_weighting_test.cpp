#include "core/likelihood/shape_weighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lineloc {
namespace {

ScanSample at(double x, double y) {
  return {static_cast<float>(x), static_cast<float>(y), 1.0f, static_cast<float>(std::hypot(x, y))};
}

TEST(ShapeWeighting, KeepsWallsAndDownWeightsCrowns) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ScanSample> samples;
  for (double t = -5; t <= 5; t += 0.25) samples.push_back(at(8.0 + noise(rng), t));  // a near wall
  const size_t wall_end = samples.size();
  for (int i = 0; i < 200; ++i) {  // a crown 2.5 m across, seen 6 m away
    const double dx = 2.5 * u(rng), dy = 2.5 * u(rng);
    if (dx * dx + dy * dy <= 6.25) samples.push_back(at(-6.0 + dx, dy));
  }
  const std::vector<float> f = apply_shape_weights(samples, ShapeWeightOptions{});
  double wall = 0, crown = 0;
  for (size_t i = 0; i < f.size(); ++i) (i < wall_end ? wall : crown) += f[i];
  wall /= wall_end;
  crown /= f.size() - wall_end;
  EXPECT_GT(wall, 0.9);
  EXPECT_LT(crown, 0.5);
  EXPECT_FLOAT_EQ(samples[0].weight, f[0]);  // the factors were applied
}

TEST(ShapeWeighting, AFarWallMayBeAsThickAsStereoErrorThere) {
  std::mt19937 rng(5);
  const ShapeWeightOptions o;
  const double range = 30.0;
  std::normal_distribution<double> depth(0.0, o.range_noise_per_m2 * range * range);
  std::vector<ScanSample> samples;
  for (double t = -6; t <= 6; t += 0.25) samples.push_back(at(range + depth(rng), t));
  const std::vector<float> f = apply_shape_weights(samples, o);
  double mean = 0;
  for (float v : f) mean += v;
  EXPECT_GT(mean / f.size(), 0.8);
}

TEST(ShapeWeighting, AWallAsThickAsItsOwnRangeSigmaIsKept) {
  // A wall 6 m away whose points say their depth sigma is 0.5 m (a poorer matcher, a shorter focal length):
  // twelve times the default range formula's 0.04 m. With the samples' own sigma the wall keeps its weight;
  // with the formula it is taken for a blob.
  std::mt19937 rng(5);
  const double range = 6.0, sigma = 0.5;
  std::normal_distribution<double> depth(0.0, sigma);
  std::vector<ScanSample> known, unknown;
  for (double t = -8; t <= 8; t += 0.1) {
    ScanSample s = at(range + depth(rng), t);
    unknown.push_back(s);
    s.range_sigma = static_cast<float>(sigma);
    known.push_back(s);
  }
  auto mean = [](const std::vector<float>& f) {
    double m = 0;
    for (float v : f) m += v;
    return m / f.size();
  };
  const double kept = mean(apply_shape_weights(known, ShapeWeightOptions{}));
  const double formula = mean(apply_shape_weights(unknown, ShapeWeightOptions{}));
  EXPECT_GT(kept, 0.8);
  EXPECT_LT(formula, 0.7);
  EXPECT_GT(kept - formula, 0.15);
}

TEST(ShapeWeighting, IsolatedSamplesAndDisabledLeaveWeights) {
  std::vector<ScanSample> samples{at(5, 0), at(-5, 3), at(0, 9)};
  for (float v : apply_shape_weights(samples, ShapeWeightOptions{})) EXPECT_EQ(v, 1.0f);
  ShapeWeightOptions off;
  off.radius = 0;
  std::vector<ScanSample> blob;
  for (int i = 0; i < 50; ++i) blob.push_back(at(5 + 0.05 * (i % 7), 0.07 * (i / 7)));
  for (float v : apply_shape_weights(blob, off)) EXPECT_EQ(v, 1.0f);
  EXPECT_FALSE(validate(ShapeWeightOptions{.radius = -1}).ok());
}

}  // namespace
}  // namespace lineloc

#include "core/mcl/motion_prior.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include <yaml-cpp/yaml.h>

#include "core/mcl/localizer.hpp"
#include "core/mcl/localizer_options_yaml.hpp"
#include "tests/unit/mcl/synthetic_world.hpp"

namespace lineloc {
namespace {

// A drive with turns, in increments as the daemon's odometry brings them.
std::vector<Pose2> curvy_drive() {
  std::vector<Pose2> steps;
  for (int k = 0; k < 40; ++k) steps.push_back({0.25, 0.0, k < 20 ? 0.04 : -0.02});
  return steps;
}

TEST(MotionPrior, CovarianceIsThatOfTheSampledMotion) {
  const MotionNoise noise;
  MotionPrior prior;
  ParticleSet ps;
  for (int i = 0; i < 20000; ++i) ps.push_back({0.0, 0.0, 0.0});
  std::mt19937_64 rng(5);
  for (const Pose2& step : curvy_drive()) {
    apply_motion(ps, step, noise, rng);
    prior.add(step, noise);
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Pose2& p : ps.poses) mean += Eigen::Vector3d(p.x, p.y, p.theta);
  mean /= ps.size();
  // The linearized mean: heading noise shortens the mean path a little (E cos e < 1).
  EXPECT_NEAR(mean.x(), prior.delta().x, 0.03);
  EXPECT_NEAR(mean.y(), prior.delta().y, 0.03);
  EXPECT_NEAR(mean.z(), prior.delta().theta, 0.002);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Pose2& p : ps.poses) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.theta) - mean;
    cov += d * d.transpose();
  }
  cov /= ps.size();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double scale = std::sqrt(cov(r, r) * cov(c, c));
      EXPECT_NEAR(prior.covariance()(r, c), cov(r, c), 0.05 * scale) << r << "," << c;
    }
  }
  // The heading noise of early increments moves later positions: the lateral spread exceeds the per-step sum.
  EXPECT_GT(prior.covariance()(1, 1), prior.covariance()(0, 0));
}

TEST(MotionPrior, DensityPeaksAtTheAnchorMovedByTheOdometryInTheAnchorsFrame) {
  const MotionNoise noise;
  MotionPrior prior;
  prior.add({5.0, 0.0, 0.0}, noise);
  const Pose2 anchor{10.0, 20.0, M_PI / 2};  // facing north: 5 m forward is (10, 25)
  const double at_mean = prior.log_density(anchor, {10.0, 25.0, M_PI / 2});
  EXPECT_NEAR(at_mean, 0.0, 1e-9);
  EXPECT_LT(prior.log_density(anchor, {10.0, 25.3, M_PI / 2}), at_mean - 1.0);
  EXPECT_LT(prior.log_density(anchor, {10.0, 25.0, M_PI / 2 + 0.1}), at_mean - 1.0);
  // Heading wraps: the same pose given with theta +- 2 pi has the same density.
  EXPECT_NEAR(prior.log_density(anchor, {10.0, 25.1, M_PI / 2 - 2 * M_PI}),
              prior.log_density(anchor, {10.0, 25.1, M_PI / 2}), 1e-9);
  prior.reset();
  EXPECT_EQ(prior.covariance(), Eigen::Matrix3d::Zero());
  EXPECT_LT(prior.log_density(anchor, {10.0, 20.1, M_PI / 2}), -100.0);  // no motion: the anchor only
}

// Spread along x of the particles (weighted), after a drive along a lone straight wall that says nothing
// about x. The start search spawns the cloud. The odometry misses a sideways creep of 0.3 m per scan, so
// each scan moves the cloud's y by more than the motion noise and is tempered in stages, with moves.
double spread_along_a_lone_wall(bool move_prior, uint64_t seed) {
  LineMap map;
  map.polygons.push_back({{{-300, 10}, {400, 10}, {400, 20}, {-300, 20}}, 10.0, ""});
  LocalizerOptions o;
  o.initial_particles = 3000;
  o.kld.max_particles = 5000;
  o.recovery.enabled = false;
  o.tempering.move_prior = move_prior;
  auto loc = Localizer::create(map, o, seed, serial_executor());
  if (!loc.ok()) return -1;
  Pose2 truth{0.0, 0.0, 0.0};
  (*loc)->reset(InitialPose{0.0, 0.0, 0.3, 0.0, 0.05});
  (*loc)->correct(testing::ideal_scan(map, truth));
  for (int k = 0; k < 8; ++k) {
    truth = truth.compose({5.0, 0.3, 0.0});
    (*loc)->predict({5.0, 0.0, 0.0});
    (*loc)->correct(testing::ideal_scan(map, truth));
  }
  const ParticleSet& ps = (*loc)->particles();
  std::vector<double> w;
  normalized_weights(ps.log_weights, w);
  double mx = 0, vx = 0;
  for (size_t i = 0; i < w.size(); ++i) mx += w[i] * ps.poses[i].x;
  for (size_t i = 0; i < w.size(); ++i) vx += w[i] * (ps.poses[i].x - mx) * (ps.poses[i].x - mx);
  return std::sqrt(vx);
}

TEST(MotionPrior, MovesDoNotSpreadTheCloudWhereTheScanSaysNothing) {
  // The start (sigma 0.3 m) is all that says where along the wall the robot is. Means over filter seeds.
  double with_prior = 0, likelihood_only = 0;
  const int seeds = 3;
  for (int seed = 1; seed <= seeds; ++seed) {
    const double a = spread_along_a_lone_wall(true, seed), b = spread_along_a_lone_wall(false, seed);
    ASSERT_GT(a, 0.0);
    ASSERT_GT(b, 0.0);
    std::printf("seed %d: spread along the wall with the prior %.2f m, likelihood only %.2f m\n", seed, a, b);
    with_prior += a / seeds;
    likelihood_only += b / seeds;
  }
  // The motion model alone: sqrt(0.3^2 + 8 (0.02 + 0.05 sqrt(5))^2) = 0.47 m.
  EXPECT_LT(with_prior, 0.7);
  EXPECT_GT(likelihood_only, 2 * with_prior) << "likelihood-only moves random-walk along the wall";
}

TEST(MotionPrior, OptionIsReadFromTheConfiguration) {
  auto off = localizer_options_from_yaml(YAML::Load("tempering: {move_prior: false}\n"), "c.yaml");
  ASSERT_TRUE(off.ok()) << off.error().message;
  EXPECT_FALSE(off->tempering.move_prior);
  EXPECT_TRUE(LocalizerOptions{}.tempering.move_prior);
  auto bad = localizer_options_from_yaml(YAML::Load("tempering: {move_prior: sometimes}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("move_prior"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace lineloc

// likelihood.unseen_wall_cost: the sensor model charges each pose for the map wall it should see that the
// scan leaves unconfirmed, so that a pose slid along a lone wall (every point still on the wall) scores below
// the true one.
#include <gtest/gtest.h>

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "core/mcl/localizer_options.hpp"
#include "core/mcl/localizer_options_yaml.hpp"
#include "core/mcl/sensor_model.hpp"

namespace lineloc {
namespace {

// One long building whose south face (y = 0, x from -5 to 55) is all a robot south of it sees.
LineMap lone_building() {
  LineMap map;
  map.polygons.push_back({{{-5.0, 0.0}, {55.0, 0.0}, {55.0, 10.0}, {-5.0, 10.0}}, 10.0, ""});
  return map;
}

// Points on the south face within `range` of `truth`, in its robot frame: the wall's west end is in view,
// its far part east is beyond the range.
OmniScan south_face_scan(const Pose2& truth, double range) {
  OmniScan scan;
  const Pose2 inv = truth.inverse();
  for (double x = -5.0; x <= 55.0; x += 0.1) {
    if (std::hypot(x - truth.x, truth.y) > range) continue;
    const Vec2 r = inv.apply(Vec2(x, 0.0));
    for (float z : {1.5f, 4.0f})
      scan.points.push_back({static_cast<float>(r.x()), static_cast<float>(r.y()), z, 1.0f});
  }
  return scan;
}

// Scores of the truth and of the truth slid `slide` metres east along the wall.
std::pair<double, double> truth_and_slid(double unseen_wall_cost, double slide) {
  LocalizerOptions o;
  o.likelihood.unseen_wall_cost = unseen_wall_cost;
  auto model = SensorModelImpl::create(lone_building(), o);
  EXPECT_TRUE(model.ok());
  const Pose2 truth{0.0, -8.0, 0.4};
  const OmniScan scan = south_face_scan(truth, o.paper.max_range - 1.0);
  const ScanSamples samples = make_scan_samples(scan, o.samples);
  (*model)->prepare(scan, samples);
  const std::vector<Pose2> poses{truth, {truth.x + slide, truth.y, truth.theta}};
  std::vector<double> out(poses.size());
  (*model)->score_all(poses, out, serial_executor());
  return {out[0], out[1]};
}

TEST(UnseenWall, WithoutTheChargeASlideAlongALoneWallCostsNothing) {
  const auto [truth, slid] = truth_and_slid(0.0, 4.0);
  EXPECT_NEAR(truth, slid, 0.01);  // every point still lies on the wall
}

TEST(UnseenWall, TheChargeRanksTheTruthAboveASlideAlongTheWall) {
  const double cost = 0.01;
  const auto [truth, slid] = truth_and_slid(cost, 4.0);
  // The slid pose should see the wall's last 4 m before its west end, where the scan has nothing.
  EXPECT_GT(truth - slid, 0.5 * cost * 4.0);
  EXPECT_LT(truth - slid, 2.0 * cost * 4.0);
}

TEST(UnseenWall, OptionsAreValidated) {
  LocalizerOptions o;
  o.likelihood.unseen_wall_cost = -0.1;
  EXPECT_FALSE(validate(o).ok());
  o.likelihood.unseen_wall_cost = 0.01;
  EXPECT_TRUE(validate(o).ok());
  o.likelihood.unseen_wall_spacing = 0.0;
  EXPECT_FALSE(validate(o).ok());
  auto bad = localizer_options_from_yaml(YAML::Load("likelihood: {unseen_wall_seen_radius: 0}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("unseen_wall_seen_radius"), std::string::npos) << bad.error().message;
  auto good = localizer_options_from_yaml(
      YAML::Load(
          "likelihood: {unseen_wall_cost: 0.02, unseen_wall_spacing: 0.5, unseen_wall_seen_radius: 1}\n"),
      "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->likelihood.unseen_wall_cost, 0.02);
  EXPECT_EQ(good->likelihood.unseen_wall_spacing, 0.5);
  EXPECT_EQ(good->likelihood.unseen_wall_seen_radius, 1.0);
}

}  // namespace
}  // namespace lineloc

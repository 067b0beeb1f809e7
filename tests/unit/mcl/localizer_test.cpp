#include "core/mcl/localizer.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>
#include "core/mcl/global_search.hpp"
#include "core/mcl/localizer_options_yaml.hpp"
#include "tests/unit/mcl/synthetic_world.hpp"

namespace lineloc {
namespace {

LocalizerOptions small_localizer_options() {
  LocalizerOptions o;
  o.initial_particles = 3000;
  o.kld.max_particles = 5000;
  return o;
}

TEST(GlobalSearch, FindsTheTruePoseAmongTopCandidates) {
  const LineMap map = testing::synthetic_city();
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  FieldLikelihood lik(*field, FieldLikelihoodOptions{});
  const Pose2 truth{70.5, 95.5, -1.0};
  const ScanSamples samples = make_scan_samples(testing::ideal_scan(map, truth), ScanSampleOptions{});
  const auto c = global_search(lik, samples, SearchRegion{field->map_extent(), std::nullopt, 0},
                               GlobalSearchOptions{}, serial_executor());
  ASSERT_FALSE(c.empty());
  EXPECT_LT((c[0].pose.translation() - truth.translation()).norm(), 1.5);
  EXPECT_LT(std::abs(wrap_angle(c[0].pose.theta - truth.theta)), deg2rad(4.0));
}

TEST(Localizer, ConvergesFromRoughStartAndTracksMotion) {
  const LineMap map = testing::synthetic_city();
  auto loc = Localizer::create(map, small_localizer_options(), 42, serial_executor());
  ASSERT_TRUE(loc.ok()) << loc.error().message;
  Pose2 truth{70.5, 70.5, 0.3};
  (*loc)->reset(InitialPose{73.0, 68.0, 5.0, std::nullopt, std::nullopt});
  CorrectionReport r = (*loc)->correct(testing::ideal_scan(map, truth));
  EXPECT_GT(r.searched, 0);
  for (int k = 0; k < 3; ++k) {
    const Pose2 step{3.0, 0.0, 0.05};
    truth = truth.compose(step);
    (*loc)->predict(step);
    r = (*loc)->correct(testing::ideal_scan(map, truth));
  }
  EXPECT_TRUE(r.estimate.converged);
  EXPECT_LT((r.estimate.pose.translation() - truth.translation()).norm(), 0.3);
  EXPECT_LT(std::abs(wrap_angle(r.estimate.pose.theta - truth.theta)), deg2rad(1.0));
}

TEST(Localizer, SameSeedSameResult) {
  const LineMap map = testing::synthetic_city();
  const Pose2 truth{70.5, 45.5, 2.0};
  Pose2 results[2];
  for (Pose2& out : results) {
    auto loc = Localizer::create(map, small_localizer_options(), 9, serial_executor());
    ASSERT_TRUE(loc.ok());
    (*loc)->reset(std::nullopt);
    out = (*loc)->correct(testing::ideal_scan(map, truth)).estimate.pose;
  }
  EXPECT_EQ(results[0].x, results[1].x);
  EXPECT_EQ(results[0].theta, results[1].theta);
}

TEST(LocalizerOptionsYaml, ReadsKnownKeysAndRejectsUnknownOnes) {
  auto ok =
      localizer_options_from_yaml(YAML::Load("tempering: {evidence: 12}\nsensor_model: paper\n"), "c.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->tempering.evidence, 12);
  EXPECT_EQ(ok->sensor_model, SensorModel::kPaper);
  auto bad = localizer_options_from_yaml(YAML::Load("tempering:\n  evidense: 12\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("c.yaml:2: localization.tempering.evidense: unknown key"),
            std::string::npos)
      << bad.error().message;
  auto wrong = localizer_options_from_yaml(YAML::Load("initial_particles: many\n"), "c.yaml");
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("initial_particles"), std::string::npos);
  auto invalid = localizer_options_from_yaml(YAML::Load("likelihood: {floor: 2}\n"), "c.yaml");
  ASSERT_FALSE(invalid.ok());
  EXPECT_NE(invalid.error().message.find("floor"), std::string::npos);
}

}  // namespace
}  // namespace lineloc

namespace lineloc {
namespace {

TEST(Localizer, PaperSensorModelTracksFromAKnownStart) {
  const LineMap map = testing::synthetic_city();
  LocalizerOptions o = small_localizer_options();
  o.sensor_model = SensorModel::kPaper;
  auto loc = Localizer::create(map, o, 5, serial_executor());
  ASSERT_TRUE(loc.ok()) << loc.error().message;
  Pose2 truth{70.5, 70.5, 0.3};
  (*loc)->reset(InitialPose{71.0, 70.0, 1.0, 0.35, 0.1});
  CorrectionReport r = (*loc)->correct(testing::ideal_scan(map, truth));
  for (int k = 0; k < 3; ++k) {
    const Pose2 step{3.0, 0.0, 0.05};
    truth = truth.compose(step);
    (*loc)->predict(step);
    r = (*loc)->correct(testing::ideal_scan(map, truth));
  }
  EXPECT_LT((r.estimate.pose.translation() - truth.translation()).norm(), 0.5);
  EXPECT_LT(std::abs(wrap_angle(r.estimate.pose.theta - truth.theta)), deg2rad(2.0));
}

}  // namespace
}  // namespace lineloc

namespace lineloc {
namespace {

// Tracks at A, then is carried to B without odometry; returns the scan (counted from the kidnap) at which
// recovery first injected particles, and whether the filter ended at B.
std::pair<int, bool> scans_until_injection(int confirmations,
                                           const LocalizerOptions& base = small_localizer_options()) {
  const LineMap map = testing::synthetic_city();
  LocalizerOptions o = base;
  o.recovery.confirmations = confirmations;
  o.recovery.stitch_scans = 1;  // the single-scan flow: nominated at the kidnap, confirmed scan by scan
  auto loc = Localizer::create(map, o, 11, serial_executor());
  if (!loc.ok()) return {-2, false};
  Pose2 truth{70.5, 70.5, 0.3};
  (*loc)->reset(InitialPose{70.5, 70.5, 1.0, 0.3, 0.1});
  for (int k = 0; k < 4; ++k) (*loc)->correct(testing::ideal_scan(map, truth));
  truth = Pose2{20.5, 120.5, -1.2};  // kidnapped: about 70 m away, no odometry of it
  int injected_at = -1;
  CorrectionReport r;
  for (int k = 0; k < 8; ++k) {
    r = (*loc)->correct(testing::ideal_scan(map, truth));
    if (injected_at < 0 && r.injected > 0) injected_at = k;
  }
  return {injected_at, (r.estimate.pose.translation() - truth.translation()).norm() < 1.0};
}

TEST(LocalizerRecovery, AChallengerMustWinTheConfiguredNumberOfScansBeforeInjection) {
  const auto [once, found_once] = scans_until_injection(1);
  const auto [twice, found_twice] = scans_until_injection(2);
  // Scan 0 after the kidnap nominates places; with one confirmation scan 1 injects, with two scan 2 does.
  ASSERT_GE(once, 1);
  EXPECT_EQ(twice, once + 1);
  EXPECT_TRUE(found_once);
  EXPECT_TRUE(found_twice);
}

TEST(LocalizerRecovery, SearchesNearTheLostEstimateOnAFinerGrid) {
  // A whole-map search too coarse to nominate the place the robot was carried to (70 m away).
  LocalizerOptions coarse = small_localizer_options();
  coarse.global_search.position_step = 9.0;
  coarse.global_search.heading_step_deg = 30.0;
  coarse.global_search.top_k = 20;
  LocalizerOptions whole_map_only = coarse;
  whole_map_only.recovery.near_radius = 0;
  EXPECT_FALSE(scans_until_injection(2, whole_map_only).second);
  // The near search (100 m around the estimate, 1 m / 3 deg) finds it.
  EXPECT_TRUE(scans_until_injection(2, coarse).second);
}

TEST(LocalizerRecovery, NearSearchOptionsAreValidated) {
  auto bad = localizer_options_from_yaml(YAML::Load("recovery: {near_radius: -1}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("near_radius"), std::string::npos) << bad.error().message;
  auto step =
      localizer_options_from_yaml(YAML::Load("recovery: {near_search: {position_step: 0}}\n"), "c.yaml");
  ASSERT_FALSE(step.ok());
  EXPECT_NE(step.error().message.find("recovery.near_"), std::string::npos) << step.error().message;
  auto good = localizer_options_from_yaml(
      YAML::Load("recovery: {near_radius: 60, near_search: {top_k: 500}}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->recovery.near_radius, 60.0);
  EXPECT_EQ(good->recovery.near_search.top_k, 500);
}

TEST(LocalizerOptionsYaml, SeeThroughKeysAreReadAndValidated) {
  auto bad = localizer_options_from_yaml(YAML::Load("likelihood: {free_cell: 0}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("free_cell"), std::string::npos) << bad.error().message;
  auto good = localizer_options_from_yaml(
      YAML::Load("likelihood: {see_through_penalty: 2, free_ratio: 0.25, free_clearance: 3}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->likelihood.see_through_penalty, 2.0);
  EXPECT_EQ(good->likelihood.free_ratio, 0.25);
  EXPECT_EQ(good->likelihood.free_clearance, 3.0);
}

TEST(LocalizerOptionsYaml, ModeFloorKeysAreReadAndValidated) {
  auto good = localizer_options_from_yaml(
      YAML::Load("mode_floor: {floor: 50, min_share: 1.0e-5, max_modes: 12, cell: 2}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->mode_floor.floor, 50);
  EXPECT_EQ(good->mode_floor.min_share, 1e-5);
  EXPECT_EQ(good->mode_floor.max_modes, 12);
  EXPECT_EQ(good->mode_floor.cell, 2.0);
  EXPECT_EQ(LocalizerOptions{}.mode_floor.floor, 50);  // on by default since session 21
  auto bad = localizer_options_from_yaml(YAML::Load("mode_floor: {min_share: 2}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("localization.mode_floor.min_share"), std::string::npos)
      << bad.error().message;
}

TEST(LocalizerOptionsYaml, MapCorrectionKeysAreReadAndValidated) {
  auto good = localizer_options_from_yaml(
      YAML::Load("map_correction: {enabled: true, prior_sigma: 0.8, scan_sigma: 0.4, min_sigma: 0.05, "
                 "pose_sigma: 0.2, max_position_sigma: 0.6, match_distance: 2.5, max_offset: 4, "
                 "min_weight: 3, apply_step: 0.2}\n"),
      "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_TRUE(LocalizerOptions{}.map_correction.enabled);  // on by default since session 21
  const MapCorrectionOptions& m = good->map_correction;
  EXPECT_TRUE(m.enabled);
  EXPECT_EQ(m.prior_sigma, 0.8);
  EXPECT_EQ(m.scan_sigma, 0.4);
  EXPECT_EQ(m.min_sigma, 0.05);
  EXPECT_EQ(m.pose_sigma, 0.2);
  EXPECT_EQ(m.max_position_sigma, 0.6);
  EXPECT_EQ(m.match_distance, 2.5);
  EXPECT_EQ(m.max_offset, 4.0);
  EXPECT_EQ(m.min_weight, 3.0);
  EXPECT_EQ(m.apply_step, 0.2);
  auto bad = localizer_options_from_yaml(YAML::Load("map_correction: {scan_sigma: -1}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("localization.map_correction.scan_sigma"), std::string::npos)
      << bad.error().message;
  auto unknown = localizer_options_from_yaml(YAML::Load("map_correction: {prior: 1}\n"), "c.yaml");
  EXPECT_FALSE(unknown.ok());
}

TEST(LocalizerOptionsYaml, OdometryScaleKeysAreReadAndValidated) {
  EXPECT_TRUE(LocalizerOptions{}.odometry_scale.enabled);  // the default since session 29
  auto good = localizer_options_from_yaml(
      YAML::Load("odometry_scale: {enabled: false, prior_sigma: 0.01, gate: 2, max_position_sigma: 0.3}\n"),
      "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_FALSE(good->odometry_scale.enabled);
  EXPECT_EQ(good->odometry_scale.prior_sigma, 0.01);
  EXPECT_EQ(good->odometry_scale.gate, 2.0);
  EXPECT_EQ(good->odometry_scale.max_position_sigma, 0.3);
  auto bad = localizer_options_from_yaml(YAML::Load("odometry_scale: {max_scale: 0.9}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("localization.odometry_scale.max_scale"), std::string::npos)
      << bad.error().message;
  auto typo = localizer_options_from_yaml(YAML::Load("odometry_scale: {scale: 1}\n"), "c.yaml");
  EXPECT_FALSE(typo.ok());
}

TEST(LocalizerOptionsYaml, CalibrationTrustIsOneTableForBothCalibrations) {
  auto good = localizer_options_from_yaml(
      YAML::Load("calibration_trust: {max_sigma_theta_deg: 2, min_mode_weight: 0.9}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->calibration_trust.max_sigma_theta_deg, 2.0);
  EXPECT_EQ(good->calibration_trust.min_mode_weight, 0.9);
  auto bad = localizer_options_from_yaml(YAML::Load("calibration_trust: {min_mode_weight: 1.5}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("localization.calibration_trust.min_mode_weight"), std::string::npos)
      << bad.error().message;
  // The calibrations' own copies of the test are gone: an old key is refused, not silently ignored.
  EXPECT_FALSE(
      localizer_options_from_yaml(YAML::Load("odometry_scale: {trusted_weight: 0.8}\n"), "c.yaml").ok());
}

TEST(LocalizerOptionsYaml, OdometryCalibrationAndBuildingBalanceKeysAreReadAndValidated) {
  auto good = localizer_options_from_yaml(
      YAML::Load(
          "odometry_calibration: {enabled: false, prior_drift_deg_per_m: 0.2, gate_deg: 5}\n"
          "likelihood: {quadrature_sigma: true, inside_floor_only: true, search_inside_floor_only: true,\n"
          "             building_balance: {enabled: true, building_sigma: 0.5}}\n"),
      "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_FALSE(good->odometry_calibration.enabled);
  EXPECT_EQ(good->odometry_calibration.prior_drift_deg_per_m, 0.2);
  EXPECT_EQ(good->odometry_calibration.gate_deg, 5.0);
  EXPECT_TRUE(good->likelihood.quadrature_sigma);
  EXPECT_TRUE(good->likelihood.inside_floor_only);
  EXPECT_TRUE(good->likelihood.search_inside_floor_only);
  EXPECT_TRUE(good->likelihood.building_balance.enabled);
  EXPECT_EQ(good->likelihood.building_balance.building_sigma, 0.5);
  auto bad = localizer_options_from_yaml(YAML::Load("odometry_calibration: {forget_metres: 0}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("localization.odometry_calibration.forget_metres"), std::string::npos)
      << bad.error().message;
  auto typo =
      localizer_options_from_yaml(YAML::Load("likelihood: {building_balance: {sigma: 1}}\n"), "c.yaml");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().message.find("sigma"), std::string::npos) << typo.error().message;
}

TEST(LocalizerOptionsYaml, InteriorWallKeysAreReadAndValidated) {
  auto bad = localizer_options_from_yaml(YAML::Load("field: {interior_wall_reach: 0}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("interior_wall_reach"), std::string::npos) << bad.error().message;
  auto good = localizer_options_from_yaml(
      YAML::Load("field: {hide_interior_walls: false, interior_wall_reach: 1.5}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_FALSE(good->field.hide_interior_walls);
  EXPECT_EQ(good->field.interior_wall_reach, 1.5);
}

// Started confidently at the wrong place (B, heading known) while the robot stands at A: the fit never
// drops, it is bad from the start. Returns whether the filter ends at A.
bool finds_the_truth_after_a_wrong_start(int audit_every) {
  const LineMap map = testing::synthetic_city();
  LocalizerOptions o = small_localizer_options();
  o.recovery.audit_every = audit_every;
  o.recovery.confirmations = 1;
  auto loc = Localizer::create(map, o, 5, serial_executor());
  if (!loc.ok()) return false;
  Pose2 truth{70.5, 70.5, 0.3};
  (*loc)->reset(InitialPose{20.5, 120.5, 0.5, -1.2, 0.05});
  CorrectionReport r;
  for (int k = 0; k < 12; ++k) {
    const Pose2 step{1.0, 0.0, 0.0};
    if (k > 0) {
      truth = truth.compose(step);
      (*loc)->predict(step);
    }
    r = (*loc)->correct(testing::ideal_scan(map, truth));
  }
  return (r.estimate.pose.translation() - truth.translation()).norm() < 1.0;
}

TEST(LocalizerRecovery, AuditsFindTheTruthAfterAWrongStart) {
  EXPECT_FALSE(finds_the_truth_after_a_wrong_start(0));
  EXPECT_TRUE(finds_the_truth_after_a_wrong_start(3));
}

TEST(LocalizerRecovery, AuditIntervalIsReadAndValidated) {
  auto bad = localizer_options_from_yaml(YAML::Load("recovery: {audit_every: -1}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("audit_every"), std::string::npos) << bad.error().message;
  auto never = localizer_options_from_yaml(YAML::Load("recovery: {audit_every: 0}\n"), "c.yaml");
  ASSERT_TRUE(never.ok()) << never.error().message;
  EXPECT_EQ(never->recovery.audit_every, 0);
}

TEST(LocalizerRecovery, ConfirmationsBelowOneAreRejected) {
  auto bad = localizer_options_from_yaml(YAML::Load("recovery: {confirmations: 0}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("confirmations"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace lineloc

namespace lineloc {
namespace {

MapPolygon box_building(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 10.0, ""};
}

// An L-shaped building (no symmetry, so only one pose sees it so) with its corner at (x, y).
MapPolygon l_building(double x, double y) {
  return {{{x, y}, {x + 12, y}, {x + 12, y + 8}, {x + 6, y + 8}, {x + 6, y + 16}, {x, y + 16}}, 10.0, ""};
}

// Where the robot ends after being carried from a street of three buildings to a lone L-shaped building
// whose scan also holds a row of clutter (trees the classifier took for buildings). 200 m north stands the
// same L inside a block: there a wall of the block lies exactly where the clutter is, so by the fit alone
// the block is the better place, though the map has some 60 m of wall there that the scan never saw.
Pose2 end_after_kidnap_to_a_lone_building(double unconfirmed_wall_cost) {
  LineMap map;
  for (const MapPolygon& p :
       {box_building(10, 440, 25, 450), box_building(35, 405, 45, 420), box_building(40, 435, 55, 441)})
    map.polygons.push_back(p);
  map.polygons.push_back(l_building(100, -4));
  map.polygons.push_back(l_building(100, 196));
  for (const MapPolygon& p :
       {box_building(60, 180, 78, 228), box_building(82, 222, 96, 236), box_building(82, 172, 96, 186)})
    map.polygons.push_back(p);
  LocalizerOptions o = small_localizer_options();
  o.recovery.unconfirmed_wall_cost = unconfirmed_wall_cost;
  o.likelihood.unseen_wall_cost =
      0;  // the ranking charge alone (the likelihood's charge counts the same metres)
  auto loc = Localizer::create(map, o, 3, serial_executor());
  if (!loc.ok()) return Pose2{};
  const Pose2 street{30, 430, 0};
  (*loc)->reset(InitialPose{30, 430, 0.5, 0.0, 0.05});
  for (int k = 0; k < 4; ++k) (*loc)->correct(testing::ideal_scan(map, street));
  const Pose2 lone{95, 4, 0};
  OmniScan scan = testing::ideal_scan(map, lone);
  for (double y = -6; y <= 6; y += 0.5) {
    for (float z : {1.5f, 4.0f}) scan.points.push_back({-17.0f, static_cast<float>(y), z, 1.0f});
  }
  CorrectionReport r;
  for (int k = 0; k < 10; ++k) r = (*loc)->correct(scan);
  return r.estimate.pose;
}

TEST(LocalizerRecovery, ChallengersThatLeaveMuchOfTheirVisibleWallUnseenRankLower) {
  const Vec2 lone(95, 4), block(95, 204);
  const Pose2 by_fit = end_after_kidnap_to_a_lone_building(0.0);
  EXPECT_LT((by_fit.translation() - block).norm(), 1.0) << by_fit.x << " " << by_fit.y;
  const Pose2 with_cost = end_after_kidnap_to_a_lone_building(0.01);
  EXPECT_LT((with_cost.translation() - lone).norm(), 1.0) << with_cost.x << " " << with_cost.y;
}

TEST(LocalizerRecovery, UnconfirmedWallCostIsReadAndValidated) {
  auto bad = localizer_options_from_yaml(YAML::Load("recovery: {unconfirmed_wall_cost: -0.1}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("unconfirmed_wall_cost"), std::string::npos) << bad.error().message;
  auto good = localizer_options_from_yaml(YAML::Load("recovery: {unconfirmed_wall_cost: 0.02}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->recovery.unconfirmed_wall_cost, 0.02);
}

}  // namespace
}  // namespace lineloc

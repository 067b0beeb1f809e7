#include "core/mcl/scan_history.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "core/likelihood/distance_field.hpp"
#include "core/likelihood/field_likelihood.hpp"
#include "core/mcl/global_search.hpp"
#include "core/mcl/localizer.hpp"
#include "core/mcl/localizer_options_yaml.hpp"
#include "tests/unit/mcl/synthetic_world.hpp"

namespace lineloc {
namespace {

ScanSamples one_sample_at(float x, float y) {
  ScanSamples s;
  s.samples.push_back(ScanSample{.x = x, .y = y, .weight = 1.0f, .range = std::hypot(x, y)});
  s.total_weight = 1;
  return s;
}

TEST(ScanHistory, KeptFramesFollowTheOdometry) {
  // A landmark at (10, 5) in the world, seen from T0 and then, after two odometry steps, from T2.
  const Pose2 t0{1.0, 2.0, 0.3};
  const Vec2 landmark(10.0, 5.0);
  const Vec2 seen0 = t0.inverse().apply(landmark);
  ScanHistory history(3);
  history.add(one_sample_at(static_cast<float>(seen0.x()), static_cast<float>(seen0.y())));
  const Pose2 d1{2.0, 0.5, 0.2}, d2{1.5, -0.3, -0.4};
  history.advance(d1);
  history.advance(d2);
  const Pose2 t2 = t0.compose(d1).compose(d2);
  ASSERT_EQ(history.size(), 1);
  const ScanHistory::Entry& e = history.entries().front();
  // Scan 0's sample, placed by its frame, is where the landmark lies in the robot frame of T2.
  const Vec2 placed = e.frame.apply(Vec2(e.samples.samples[0].x, e.samples.samples[0].y));
  const Vec2 expected = t2.inverse().apply(landmark);
  EXPECT_NEAR(placed.x(), expected.x(), 1e-5);
  EXPECT_NEAR(placed.y(), expected.y(), 1e-5);
  EXPECT_NEAR(e.travelled, d1.translation().norm() + d2.translation().norm(), 1e-12);
}

TEST(ScanHistory, KeepsAtMostItsCapacityAndForgetsOnRequest) {
  ScanHistory history(3);
  for (int k = 0; k < 5; ++k) history.add(one_sample_at(static_cast<float>(k), 0.0f));
  ASSERT_EQ(history.size(), 3);
  EXPECT_EQ(history.entries().front().samples.samples[0].x, 2.0f);  // the oldest two went
  history.keep_newest(1);
  ASSERT_EQ(history.size(), 1);
  EXPECT_EQ(history.entries().front().samples.samples[0].x, 4.0f);
  history.clear();
  EXPECT_EQ(history.size(), 0);
}

TEST(MergePrepared, ScoresTheWeightedMeanOfThePartsEachAtItsFrame) {
  const LineMap map = testing::synthetic_city();
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok()) << field.error().message;
  FieldLikelihoodOptions fo;
  fo.see_through_penalty = 0;  // free cells too are moved rigidly; the mean is simplest to state without them
  const FieldLikelihood lik(*field, fo);
  const ScanSampleOptions so;
  const Pose2 a{70.5, 70.5, 0.3}, b{74.0, 72.0, 0.9};
  const PreparedScan pa = lik.prepare(make_scan_samples(testing::ideal_scan(map, a), so));
  const PreparedScan pb = lik.prepare(make_scan_samples(testing::ideal_scan(map, b), so));
  // The common frame is b's: a's frame in it is b^-1 a.
  const std::vector<PreparedScan> parts{pa, pb};
  const std::vector<Pose2> frames{b.inverse().compose(a), Pose2{}};
  const PreparedScan merged = merge_prepared(parts, frames);
  ASSERT_EQ(merged.size(), pa.size() + pb.size());
  const Pose2 probe{74.3, 71.6, 0.95};
  const double wa = 1.0 / pa.inv_total_weight, wb = 1.0 / pb.inv_total_weight;
  const double expected =
      (wa * lik.score(pa, probe.compose(frames[0])) + wb * lik.score(pb, probe)) / (wa + wb);
  EXPECT_NEAR(lik.score(merged, probe), expected, 1e-4);
  // At the truth both parts fit at once.
  EXPECT_GT(lik.score(merged, b), lik.score(merged, probe));
}

// Two identical L-shaped buildings 200 m apart; north of the first stands a small building, out of range
// from where the robot starts and in range two scans later. The first scans cannot tell the twins apart.
LineMap twin_world() {
  LineMap map;
  for (double x0 : {0.0, 200.0}) {
    map.polygons.push_back(
        {{{x0, 0}, {x0 + 12, 0}, {x0 + 12, 8}, {x0 + 6, 8}, {x0 + 6, 16}, {x0, 16}}, 10.0, ""});
  }
  map.polygons.push_back({{{-22, 31}, {-8, 31}, {-8, 44}, {-22, 44}}, 10.0, ""});
  return map;
}

constexpr double kTwinRange = 20.0;  // metres the scans reach

TEST(StitchedSearch, TwinsTieOnOneScanAndTheRouteTellsThemApart) {
  const LineMap map = twin_world();
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok()) << field.error().message;
  FieldLikelihoodOptions fo;
  fo.see_through_penalty = 0;  // ideal scans see every wall, the far side of a building too
  const FieldLikelihood lik(*field, fo);
  const ScanSampleOptions so;
  const Pose2 step{5.0, 0.0, 0.0};
  std::vector<Pose2> route{{-6.0, 4.0, M_PI / 2}};
  for (int k = 0; k < 2; ++k) route.push_back(route.back().compose(step));
  const GlobalSearchOptions o{
      .position_step = 1.0, .heading_step_deg = 5.0, .sigma = 1.0, .max_samples = 200, .top_k = 50};
  const SearchRegion region{field->map_extent(), std::nullopt, 0};
  const Pose2 twin_offset{200.0, 0.0, 0.0};
  auto score_at = [&](const PreparedScan& p, const Pose2& pose) { return lik.score(p, pose); };

  // The first scan alone: the truth and its twin fit alike.
  const PreparedScan first =
      lik.prepare(make_scan_samples(testing::ideal_scan(map, route[0], kTwinRange), so));
  const Pose2 twin0{route[0].x + twin_offset.x, route[0].y, route[0].theta};
  EXPECT_NEAR(score_at(first, route[0]), score_at(first, twin0), 0.005);

  // All three, stitched in the last scan's frame: only the truth fits them all.
  ScanHistory history(3);
  for (size_t k = 0; k < route.size(); ++k) {
    if (k > 0) history.advance(step);
    history.add(make_scan_samples(testing::ideal_scan(map, route[k], kTwinRange), so));
  }
  std::vector<PreparedScan> parts;
  std::vector<Pose2> frames;
  for (const ScanHistory::Entry& e : history.entries()) {
    parts.push_back(lik.prepare(search_samples(e.samples, o.max_samples), o.sigma));
    frames.push_back(e.frame);
  }
  const PreparedScan stitched = merge_prepared(parts, frames);
  const Pose2 last = route.back();
  const Pose2 twin_last{last.x + twin_offset.x, last.y, last.theta};
  // The small building's samples miss every wall at the twin: about 0.04 per sample over the three scans.
  EXPECT_GT(score_at(stitched, last), score_at(stitched, twin_last) + 0.02);
  const std::vector<Candidate> best = global_search(lik, stitched, region, o, serial_executor());
  ASSERT_FALSE(best.empty());
  EXPECT_LT((best.front().pose.translation() - last.translation()).norm(), 1.5);
}

TEST(LocalizerRecovery, StitchedScansCarryAKidnappedRobotToTheTwinItsRouteConfirms) {
  LineMap map = twin_world();
  // Where the robot is tracked before the kidnap, far from both twins.
  map.polygons.push_back({{{100, 100}, {112, 100}, {112, 109}, {100, 109}}, 10.0, ""});
  map.polygons.push_back({{{88, 114}, {95, 114}, {95, 126}, {88, 126}}, 10.0, ""});
  LocalizerOptions o;
  o.initial_particles = 3000;
  o.kld.max_particles = 5000;
  ASSERT_EQ(o.recovery.stitch_scans, 3);
  auto loc = Localizer::create(map, o, 9, serial_executor());
  ASSERT_TRUE(loc.ok()) << loc.error().message;
  Pose2 truth{96, 96, 0.4};
  (*loc)->reset(InitialPose{96, 96, 0.5, 0.4, 0.05});
  for (int k = 0; k < 4; ++k) (*loc)->correct(testing::ideal_scan(map, truth, kTwinRange));
  ASSERT_LT(((*loc)->estimate().pose.translation() - truth.translation()).norm(), 1.0);
  truth = Pose2{-6.0, 4.0, M_PI / 2};  // carried to the first twin without odometry
  const Pose2 step{5.0, 0.0, 0.0};
  CorrectionReport r;
  bool searched_the_whole_map = false;
  for (int k = 0; k < 8; ++k) {
    if (k > 0) {
      truth = truth.compose(step);
      (*loc)->predict(step);
    }
    r = (*loc)->correct(testing::ideal_scan(map, truth, kTwinRange));
    // The drop is seen at once; the search waits for three scans since it, so it runs at the third.
    if (r.searched > 0 && k < 2) ADD_FAILURE() << "searched at scan " << k << " after the kidnap";
    if (r.searched > o.recovery.near_search.top_k) searched_the_whole_map = true;
  }
  EXPECT_TRUE(searched_the_whole_map);
  EXPECT_LT((r.estimate.pose.translation() - truth.translation()).norm(), 1.0)
      << r.estimate.pose.x << " " << r.estimate.pose.y;
}

TEST(LocalizerRecovery, AKidnapJustAfterAFalseAlarmRestartsTheStitchedWindow) {
  LineMap map = twin_world();
  map.polygons.push_back({{{100, 100}, {112, 100}, {112, 109}, {100, 109}}, 10.0, ""});
  map.polygons.push_back({{{88, 114}, {95, 114}, {95, 126}, {88, 126}}, 10.0, ""});
  LocalizerOptions o;
  o.initial_particles = 3000;
  o.kld.max_particles = 5000;
  auto loc = Localizer::create(map, o, 9, serial_executor());
  ASSERT_TRUE(loc.ok()) << loc.error().message;
  Pose2 truth{96, 96, 0.4};
  (*loc)->reset(InitialPose{96, 96, 0.5, 0.4, 0.05});
  for (int k = 0; k < 4; ++k) (*loc)->correct(testing::ideal_scan(map, truth, kTwinRange));
  // A false alarm: a scan that fits the track poorly (seen from a pose 1.5 m and 8 degrees off).
  CorrectionReport alarm =
      (*loc)->correct(testing::ideal_scan(map, truth.compose(Pose2{1.5, 0.0, deg2rad(8.0)}), kTwinRange));
  ASSERT_GE(alarm.inject_share, o.recovery.min_inject);  // the window starts here...
  truth = Pose2{-6.0, 4.0, M_PI / 2};                    // the kidnap, one scan later
  const Pose2 step{5.0, 0.0, 0.0};
  CorrectionReport r;
  for (int k = 0; k < 8; ++k) {
    if (k > 0) {
      truth = truth.compose(step);
      (*loc)->predict(step);
    }
    r = (*loc)->correct(testing::ideal_scan(map, truth, kTwinRange));
    // ...and again at the kidnap, whose share jumps: without the restart, the search ran at scan 1 on a
    // window that held the false alarm's scan from before the kidnap.
    if (k == 0) {
      EXPECT_GE(r.inject_share, alarm.inject_share + o.recovery.restart_share_rise);
    }
    if (r.searched > 0 && k < 2) ADD_FAILURE() << "searched at scan " << k << " after the kidnap";
    if (k == 2) {
      EXPECT_GT(r.searched, o.recovery.near_search.top_k) << "the whole map is searched at scan 2";
    }
  }
  EXPECT_LT((r.estimate.pose.translation() - truth.translation()).norm(), 1.0)
      << r.estimate.pose.x << " " << r.estimate.pose.y;
}

TEST(LocalizerRecovery, StitchOptionsAreReadAndValidated) {
  auto bad = localizer_options_from_yaml(YAML::Load("recovery: {stitch_scans: 0}\n"), "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("stitch_scans"), std::string::npos) << bad.error().message;
  auto audits = localizer_options_from_yaml(YAML::Load("recovery: {global_audits: -1}\n"), "c.yaml");
  ASSERT_FALSE(audits.ok());
  EXPECT_NE(audits.error().message.find("global_audits"), std::string::npos) << audits.error().message;
  auto rise = localizer_options_from_yaml(YAML::Load("recovery: {restart_share_rise: 0}\n"), "c.yaml");
  ASSERT_FALSE(rise.ok());
  EXPECT_NE(rise.error().message.find("restart_share_rise"), std::string::npos) << rise.error().message;
  auto good = localizer_options_from_yaml(
      YAML::Load("recovery: {stitch_scans: 1, global_audits: 0, restart_share_rise: 0.3}\n"), "c.yaml");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->recovery.stitch_scans, 1);
  EXPECT_EQ(good->recovery.global_audits, 0);
  EXPECT_EQ(good->recovery.restart_share_rise, 0.3);
}

}  // namespace
}  // namespace lineloc

// likelihood.inside_floor_only with search_inside_floor_only false: the tracking correction charges the
// inside penalty to the floor only, while searches and recovery's comparisons keep the whole penalty.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mcl/localizer_options.hpp"
#include "core/mcl/sensor_model.hpp"

namespace lineloc {
namespace {

LineMap square_building_20m() {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 10.0, ""});
  return map;
}

// One sample 40 m ahead, scored at a pose that lays it 1.5 m behind the building's south wall.
double score_behind_the_south_wall(const FieldLikelihood& likelihood) {
  ScanSamples one;
  one.samples.push_back({40.0f, 0.0f, 1.0f, 40.0f});
  one.total_weight = 1;
  return likelihood.score(likelihood.prepare(one), Pose2{10.0, -38.5, M_PI / 2});
}

TEST(SearchLikelihood, SearchesKeepTheWholeInsidePenaltyUnlessAskedNotTo) {
  LocalizerOptions o;
  o.likelihood.inside_floor_only = false;
  auto plain = SensorModelImpl::create(square_building_20m(), o);
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE((*plain)->separate_search_likelihood());
  EXPECT_EQ(&(*plain)->search_likelihood(), &(*plain)->likelihood());

  o.likelihood.inside_floor_only = true;
  auto split = SensorModelImpl::create(square_building_20m(), o);
  ASSERT_TRUE(split.ok());
  ASSERT_TRUE((*split)->separate_search_likelihood());
  const double tracking = score_behind_the_south_wall((*split)->likelihood());
  const double search = score_behind_the_south_wall((*split)->search_likelihood());
  EXPECT_NEAR(search, score_behind_the_south_wall((*plain)->likelihood()),
              1e-6);  // the whole penalty, as by default
  EXPECT_GT(tracking, search + 0.8 * o.likelihood.inside_penalty);

  o.likelihood.search_inside_floor_only = true;
  auto both = SensorModelImpl::create(square_building_20m(), o);
  ASSERT_TRUE(both.ok());
  EXPECT_FALSE((*both)->separate_search_likelihood());
  EXPECT_NEAR(score_behind_the_south_wall((*both)->search_likelihood()), tracking, 1e-6);
}

}  // namespace
}  // namespace lineloc

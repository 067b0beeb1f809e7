// Hand-made scenes with known answers for visible_segments.
#include "core/visibility/visibility.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace lineloc {
namespace {

struct VisibilityScene {
  explicit VisibilityScene(std::vector<Segment> w)
      : walls(std::move(w)), index(SegmentIndex::build(walls).value()) {}
  std::vector<VisiblePiece> from(const Vec2& v, double range) {
    return visible_segments(index, walls, v, range, workspace);
  }
  std::vector<Segment> walls;
  SegmentIndex index;
  VisibilityWorkspace workspace;
};

// The only piece of `wall` in `pieces`; fails when there is none or more than one.
VisiblePiece only_piece(const std::vector<VisiblePiece>& pieces, std::uint32_t wall) {
  std::vector<VisiblePiece> found;
  for (const VisiblePiece& p : pieces)
    if (p.segment == wall) found.push_back(p);
  EXPECT_EQ(found.size(), 1u) << "wall " << wall;
  return found.empty() ? VisiblePiece{wall, Vec2::Zero(), Vec2::Zero(), 0, 0} : found[0];
}

bool sees(const std::vector<VisiblePiece>& pieces, std::uint32_t wall) {
  for (const VisiblePiece& p : pieces)
    if (p.segment == wall) return true;
  return false;
}

void expect_whole(const std::vector<VisiblePiece>& pieces, std::uint32_t wall) {
  const VisiblePiece p = only_piece(pieces, wall);
  EXPECT_EQ(p.t0, 0.0) << "wall " << wall;
  EXPECT_EQ(p.t1, 1.0) << "wall " << wall;
}

constexpr double kTol = 1e-12;

TEST(Visibility, WallBehindAWallIsHidden) {
  VisibilityScene scene({{{5, -1}, {5, 1}}, {{10, -1}, {10, 1}}});
  const auto seen = scene.from({0, 0}, 100);
  ASSERT_EQ(seen.size(), 1u);
  expect_whole(seen, 0);
  EXPECT_EQ(seen[0].a, Vec2(5, -1));  // fully visible walls keep their exact endpoints
  EXPECT_EQ(seen[0].b, Vec2(5, 1));
}

TEST(Visibility, PartlyOccludedWallShowsTheUncoveredPart) {
  // The front wall covers angles [0, atan(2/5)], which hides y in [0, 4] at x = 10.
  VisibilityScene scene({{{5, 0}, {5, 2}}, {{10, -2}, {10, 6}}});
  const auto seen = scene.from({0, 0}, 100);
  expect_whole(seen, 0);
  std::vector<VisiblePiece> back;
  for (const VisiblePiece& p : seen)
    if (p.segment == 1) back.push_back(p);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR((back[0].a - Vec2(10, -2)).norm(), 0, kTol);
  EXPECT_NEAR((back[0].b - Vec2(10, 0)).norm(), 0, kTol);
  EXPECT_NEAR((back[1].a - Vec2(10, 4)).norm(), 0, kTol);
  EXPECT_NEAR((back[1].b - Vec2(10, 6)).norm(), 0, kTol);
  EXPECT_NEAR(back[0].t1, 0.25, kTol);
  EXPECT_NEAR(back[1].t0, 0.75, kTol);
}

TEST(Visibility, RangeClipsWallsToTheDisc) {
  VisibilityScene scene({{{3, -10}, {3, 10}}, {{20, -1}, {20, 1}}});
  const VisiblePiece p = only_piece(scene.from({0, 0}, 5), 0);
  EXPECT_NEAR((p.a - Vec2(3, -4)).norm(), 0, kTol);
  EXPECT_NEAR((p.b - Vec2(3, 4)).norm(), 0, kTol);
  EXPECT_NEAR(p.t0, 0.3, kTol);
  EXPECT_NEAR(p.t1, 0.7, kTol);
  EXPECT_FALSE(sees(scene.from({0, 0}, 5), 1));
  EXPECT_TRUE(sees(scene.from({0, 0}, 19.999), 0));
  EXPECT_FALSE(sees(scene.from({0, 0}, 2.999), 0));  // closer than the wall's nearest point
}

TEST(Visibility, WallThroughTheViewpointIsNeitherSeenNorHiding) {
  // Wall 0 passes through the viewpoint; wall 1 crosses it behind the viewpoint's left.
  VisibilityScene scene({{{-5, 0}, {5, 0}}, {{-3, -3}, {-3, 3}}});
  const auto seen = scene.from({0, 0}, 100);
  EXPECT_FALSE(sees(seen, 0));
  expect_whole(seen, 1);  // split at the crossing and across the -x direction, merged back
}

TEST(Visibility, WallEndingAtTheViewpointIsNeitherSeenNorHiding) {
  VisibilityScene scene({{{0, 0}, {4, 4}}, {{6, 0}, {0, 6}}});
  const auto seen = scene.from({0, 0}, 100);
  EXPECT_FALSE(sees(seen, 0));
  expect_whole(seen, 1);
}

TEST(Visibility, RadiallyAlignedWallOccludesNothing) {
  VisibilityScene scene({{{2, 0}, {5, 0}}, {{8, -1}, {8, 1}}});
  const auto seen = scene.from({0, 0}, 100);
  EXPECT_FALSE(sees(seen, 0));
  expect_whole(seen, 1);
}

TEST(Visibility, ViewpointInsideARoomSeesOnlyTheRoom) {
  VisibilityScene scene({{{-2, -2}, {2, -2}},
                         {{2, -2}, {2, 2}},
                         {{2, 2}, {-2, 2}},
                         {{-2, 2}, {-2, -2}},
                         {{10, -50}, {10, 50}}});
  const auto seen = scene.from({0.5, -0.3}, 100);
  ASSERT_EQ(seen.size(), 4u);
  for (std::uint32_t w = 0; w < 4; ++w) expect_whole(seen, w);
}

TEST(Visibility, ViewpointOnACornerSeesTheOtherWallsButNotItsOwn) {
  VisibilityScene scene(
      {{{0, 0}, {4, 0}}, {{4, 0}, {4, 4}}, {{4, 4}, {0, 4}}, {{0, 4}, {0, 0}}, {{-3, -5}, {-3, 5}}});
  const auto seen = scene.from({0, 0}, 100);
  EXPECT_FALSE(sees(seen, 0));
  EXPECT_FALSE(sees(seen, 3));
  expect_whole(seen, 1);
  expect_whole(seen, 2);
  expect_whole(seen, 4);
}

TEST(Visibility, ViewpointOnAWallInteriorSeesBothSides) {
  // On the bottom wall of a room: that wall is radial; the room and the street below are both in view.
  VisibilityScene scene(
      {{{0, 0}, {4, 0}}, {{4, 0}, {4, 4}}, {{4, 4}, {0, 4}}, {{0, 4}, {0, 0}}, {{-10, -3}, {10, -3}}});
  const auto seen = scene.from({2, 0}, 100);
  EXPECT_FALSE(sees(seen, 0));
  for (std::uint32_t w : {1u, 2u, 3u, 4u}) expect_whole(seen, w);
}

TEST(Visibility, CollinearOverlappingWallsAreBothVisible) {
  VisibilityScene scene(
      {{{5, -2}, {5, 2}}, {{5, 0}, {5, 4}}, {{5, 2}, {5, -2}}});  // the third duplicates the first
  const auto seen = scene.from({0, 0}, 100);
  for (std::uint32_t w = 0; w < 3; ++w) expect_whole(seen, w);
}

TEST(Visibility, CrossingWallsHideEachOtherBeyondTheCrossing) {
  VisibilityScene scene({{{4, -2}, {8, 2}}, {{4, 2}, {8, -2}}});
  const auto seen = scene.from({0, 0}, 100);
  const VisiblePiece a = only_piece(seen, 0), b = only_piece(seen, 1);
  EXPECT_EQ(a.t0, 0.0);
  EXPECT_NEAR(a.t1, 0.5, kTol);
  EXPECT_EQ(b.t0, 0.0);
  EXPECT_NEAR(b.t1, 0.5, kTol);
}

TEST(Visibility, WallAcrossTheMinusXDirectionIsOnePiece) {
  VisibilityScene scene(
      {{{-5, -1}, {-5, 1}}, {{-9, 1}, {-9, -1}}, {{-5, 0}, {-7, 0}}});  // + a radial wall on the cut
  const auto seen = scene.from({0, 0}, 100);
  ASSERT_EQ(seen.size(), 1u);
  expect_whole(seen, 0);
}

TEST(Visibility, ConvexCornerHidesWhatIsBehindIt) {
  VisibilityScene scene({{{4, -2}, {6, 0}}, {{6, 0}, {4, 2}}, {{10, -3}, {10, 3}}});
  const auto seen = scene.from({0, 0}, 100);
  expect_whole(seen, 0);
  expect_whole(seen, 1);
  EXPECT_FALSE(sees(seen, 2));
}

TEST(Visibility, TJunctionHidesThePartBehindTheStem) {
  // Stem 1 ends on wall 0 at (8, 1) and spans the angles atan(1/8) .. atan(3/6) from the origin, so it
  // hides wall 0 for y in [1, 4].
  VisibilityScene scene({{{8, -2}, {8, 6}}, {{8, 1}, {6, 3}}});
  const auto seen = scene.from({0, 0}, 100);
  expect_whole(seen, 1);
  std::vector<VisiblePiece> wall;
  for (const VisiblePiece& p : seen)
    if (p.segment == 0) wall.push_back(p);
  ASSERT_EQ(wall.size(), 2u);
  EXPECT_NEAR((wall[0].b - Vec2(8, 1)).norm(), 0, kTol);
  EXPECT_NEAR((wall[1].a - Vec2(8, 4)).norm(), 0, kTol);
}

TEST(Visibility, InvalidQueriesSeeNothing) {
  VisibilityScene scene({{{5, -1}, {5, 1}}});
  EXPECT_TRUE(scene.from({0, 0}, 0).empty());
  EXPECT_TRUE(scene.from({0, 0}, -1).empty());
  EXPECT_TRUE(scene.from({0, 0}, std::nan("")).empty());
  EXPECT_TRUE(scene.from({std::nan(""), 0}, 10).empty());
  const std::vector<Segment> other{{{1, 1}, {2, 2}}, {{3, 3}, {4, 5}}};
  EXPECT_TRUE(visible_segments(scene.index, other, {0, 0}, 10, scene.workspace).empty());
  expect_whole(scene.from({0, 0}, std::numeric_limits<double>::infinity()), 0);
}

TEST(Visibility, RepeatedQueriesReuseTheOutputBuffer) {
  std::vector<Segment> walls;
  for (int i = 0; i < 50; ++i) walls.push_back({{10.0 + i, -5.0 - i}, {10.0 + i, 5.0 + i}});
  VisibilityScene scene(walls);
  std::vector<VisiblePiece> out;
  visible_segments(scene.index, scene.walls, {0, 0}, 1000, scene.workspace, out);
  const VisiblePiece* data = out.data();
  for (int i = 0; i < 20; ++i) {
    visible_segments(scene.index, scene.walls, {0.01 * i, 0}, 1000, scene.workspace, out);
    ASSERT_EQ(out.data(), data);
  }
}

}  // namespace
}  // namespace lineloc

#include "core/calib/image_pairing.hpp"

#include <gtest/gtest.h>

namespace lineloc::calib {
namespace {

TEST(ImagePairing, TakesTheLastNumberInTheName) {
  EXPECT_EQ(file_number("dir7/left07.jpg"), 7);
  EXPECT_EQ(file_number("cam1_0042.png"), 42);
  EXPECT_EQ(file_number("frame_0003_L.png"), 3);
  EXPECT_FALSE(file_number("left.jpg").has_value());
}

TEST(ImagePairing, MatchesByNumberWhateverTheSortedOrder) {
  // "left9" sorts after "left10" as text; by number they still pair 9 with 9.
  auto p = pair_images({"left10.jpg", "left9.jpg"}, {"right09.jpg", "right10.jpg"});
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->method, PairingMethod::kByNumber);
  ASSERT_EQ(p->pairs.size(), 2u);
  EXPECT_EQ(p->pairs[0].left, "left9.jpg");
  EXPECT_EQ(p->pairs[0].right, "right09.jpg");
  EXPECT_EQ(p->pairs[1].right, "right10.jpg");
}

TEST(ImagePairing, NamesTheImageWithoutAPartner) {
  auto p = pair_images({"left01.jpg", "left02.jpg"}, {"right01.jpg", "right03.jpg"});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message, "left02.jpg: no right image numbered 2");
}

TEST(ImagePairing, FallsBackToSortedOrderWithoutUniqueNumbers) {
  auto p = pair_images({"b.png", "a.png"}, {"y.png", "x.png"});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->method, PairingMethod::kBySortedOrder);
  EXPECT_EQ(p->pairs[0].left, "a.png");
  EXPECT_EQ(p->pairs[0].right, "x.png");
  auto dup = pair_images({"a1.png", "b1.png"}, {"c1.png", "c2.png"});  // two left images numbered 1
  ASSERT_TRUE(dup.ok());
  EXPECT_EQ(dup->method, PairingMethod::kBySortedOrder);
}

TEST(ImagePairing, CountsMustMatch) {
  auto p = pair_images({"l1.png", "l2.png", "l3.png"}, {"r1.png", "r2.png"});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message, "3 left and 2 right images: the counts must match");
}

}  // namespace
}  // namespace lineloc::calib

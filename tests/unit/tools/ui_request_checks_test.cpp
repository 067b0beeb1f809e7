#include "tools/ui/request_checks.hpp"

#include <gtest/gtest.h>

namespace lineloc::tools::ui {
namespace {

const WritePolicy kOpen{false, false, ""};
const WritePolicy kTokened{false, true, "0123456789abcdef0123456789abcdef"};

TEST(UiWriteCheck, ReadOnlyRefusesEveryWriteWith403) {
  const auto r = check_write(WritePolicy{true, false, ""}, WriteHeaders{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_NE(r->message.find("read-only"), std::string::npos);
}

TEST(UiWriteCheck, TheTokenIsNeededWhenRequiredAndMustMatch) {
  EXPECT_FALSE(check_write(kOpen, WriteHeaders{}));
  auto r = check_write(kTokened, WriteHeaders{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  r = check_write(kTokened, WriteHeaders{std::string("0123456789abcdef0123456789abcdeX"), {}, {}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  r = check_write(kTokened, WriteHeaders{std::string("0123"), {}, {}});
  ASSERT_TRUE(r);
  EXPECT_FALSE(check_write(kTokened, WriteHeaders{kTokened.token, {}, {}}));
}

TEST(UiWriteCheck, AnotherSitesPageMayNotWrite) {
  const WriteHeaders same{{}, std::string("http://127.0.0.1:8321"), std::string("127.0.0.1:8321")};
  EXPECT_FALSE(check_write(kOpen, same));
  const WriteHeaders other{{}, std::string("http://evil.example"), std::string("127.0.0.1:8321")};
  const auto r = check_write(kOpen, other);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_TRUE(check_write(kOpen, WriteHeaders{{}, std::string("http://127.0.0.1:8321"), {}}));
}

TEST(UiHost, OnlyLoopbackNamesPassOnALoopbackServer) {
  for (const char* host :
       {"localhost", "localhost:8321", "127.0.0.1", "127.0.0.1:8321", "127.1.2.3:80", "[::1]", "[::1]:8321"})
    EXPECT_TRUE(host_is_loopback(host)) << host;
  for (const char* host : {"", "evil.example", "evil.example:8321", "192.168.0.2:8321", "[::2]:8321",
                           "[::1]x", "localhost.evil.example", "127.0.0.1.evil.example"})
    EXPECT_FALSE(host_is_loopback(host)) << host;
}

TEST(UiNumbers, WholeFiniteNumbersOnly) {
  EXPECT_EQ(parse_number("12"), 12.0);
  EXPECT_EQ(parse_number("-3.5e2"), -350.0);
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("12m"));
  EXPECT_FALSE(parse_number(" 12"));
  EXPECT_FALSE(parse_number("nan"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("1e999"));
}

TEST(UiImportQuery, OriginAndBboxAreOptionalAndChecked) {
  auto none = parse_import_query("", "");
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->origin || none->bbox);
  auto both = parse_import_query("-12.05,-77.08", "-12.06,-77.09,-12.04,-77.07");
  ASSERT_TRUE(both) << both.error().message;
  EXPECT_EQ(both->origin->lat, -12.05);
  EXPECT_EQ(both->bbox->east, -77.07);
  EXPECT_FALSE(parse_import_query("-12.05", ""));
  EXPECT_FALSE(parse_import_query("-12.05,-77.08,", ""));
  EXPECT_FALSE(parse_import_query("95,0", ""));
  EXPECT_FALSE(parse_import_query("", "-12.04,-77.09,-12.06,-77.07"));  // south > north
  EXPECT_FALSE(parse_import_query("", "1,2,3"));
}

TEST(UiVisibleQuery, XAndYRequiredRangeDefaultsTo40) {
  auto q = parse_visible_query(std::string("1.5"), std::string("-2"), std::nullopt);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->x, 1.5);
  EXPECT_EQ(q->range, 40.0);
  EXPECT_FALSE(parse_visible_query(std::nullopt, std::string("1"), std::nullopt));
  EXPECT_FALSE(parse_visible_query(std::string("a"), std::string("1"), std::nullopt));
  EXPECT_FALSE(parse_visible_query(std::string("1"), std::string("1"), std::string("0")));
  EXPECT_FALSE(parse_visible_query(std::string("1"), std::string("1"), std::string("5000")));
  EXPECT_EQ(parse_visible_query(std::string("1"), std::string("1"), std::string("10"))->range, 10.0);
}

TEST(UiSetPoseBody, ParsedByTheCoreAndStrictAboutKeys) {
  auto r = parse_set_pose_body(R"({"x":1,"y":2,"theta":0.5,"sigma_xy":2})");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->x, 1.0);
  EXPECT_EQ(*r->theta, 0.5);
  EXPECT_EQ(r->sigma_xy, 2.0);
  EXPECT_FALSE(parse_set_pose_body(R"({"x":1})"));              // no y
  EXPECT_FALSE(parse_set_pose_body(R"({"x":1,"y":2,"z":3})"));  // unknown key
  EXPECT_FALSE(parse_set_pose_body(R"({"x":"1","y":2})"));      // not a number
  EXPECT_FALSE(parse_set_pose_body(R"({"x":1,"y":2,"sigma_xy":-1})"));
  EXPECT_FALSE(parse_set_pose_body(R"([1,2])"));
  EXPECT_FALSE(parse_set_pose_body(R"({"x":1,)"));
}

}  // namespace
}  // namespace lineloc::tools::ui

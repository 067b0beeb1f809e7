// LineSplitter: lines across reads, the 4096-byte limit (reported once, rest of the line discarded), garbage.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/protocol/line_splitter.hpp"

namespace lineloc::protocol {
namespace {

struct Collected {
  std::vector<std::string> lines;
  int overlong = 0;
};

void feed(LineSplitter& splitter, std::string_view bytes, Collected& out) {
  splitter.feed(
      bytes, [&](std::string_view line) { out.lines.emplace_back(line); }, [&] { ++out.overlong; });
}

TEST(LineSplitter, LinesSplitAcrossReads) {
  LineSplitter s;
  Collected c;
  feed(s, "{\"cmd\":", c);
  EXPECT_TRUE(c.lines.empty());
  feed(s, "\"poll\"}\n{\"cmd\":\"status\"}\n\n{\"cmd", c);
  ASSERT_EQ(c.lines.size(), 3u);
  EXPECT_EQ(c.lines[0], "{\"cmd\":\"poll\"}");
  EXPECT_EQ(c.lines[1], "{\"cmd\":\"status\"}");
  EXPECT_EQ(c.lines[2], "");
  EXPECT_EQ(s.finish(), std::optional<std::string>("{\"cmd"));
  EXPECT_EQ(s.finish(), std::nullopt);
}

TEST(LineSplitter, ExactlyTheLimitIsALine) {
  LineSplitter s(8);
  Collected c;
  feed(s, "12345678\n", c);
  EXPECT_EQ(c.overlong, 0);
  ASSERT_EQ(c.lines.size(), 1u);
  feed(s, "123456789\nok\n", c);
  EXPECT_EQ(c.overlong, 1);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[1], "ok");
}

TEST(LineSplitter, AMegabyteLineIsReportedOnceAndDiscarded) {
  LineSplitter s;
  Collected c;
  const std::string chunk(64 * 1024, 'x');
  for (int i = 0; i < 16; ++i) feed(s, chunk, c);
  EXPECT_EQ(c.overlong, 1);  // reported as soon as it passed 4096 bytes, not at its end
  EXPECT_EQ(s.buffered(), 0u);
  feed(s, "xxxx\n{\"cmd\":\"poll\"}\n", c);
  EXPECT_EQ(c.overlong, 1);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "{\"cmd\":\"poll\"}");
  EXPECT_EQ(s.finish(), std::nullopt);
}

TEST(LineSplitter, BinaryBytesAreJustLines) {
  LineSplitter s;
  Collected c;
  const std::string garbage("\x00\x01\xff\n\xfe\x00\n", 7);
  feed(s, garbage, c);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[0], std::string("\x00\x01\xff", 3));
  EXPECT_EQ(c.lines[1], std::string("\xfe\x00", 2));
}

}  // namespace
}  // namespace lineloc::protocol

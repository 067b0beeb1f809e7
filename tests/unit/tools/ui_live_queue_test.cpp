#include "tools/ui/live_queue.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <thread>

namespace lineloc::tools::ui {
namespace {

using std::chrono::milliseconds;

TEST(UiSse, OneEventPerProtocolLine) {
  EXPECT_EQ(sse_event(R"({"class":"POSE"})"), "data: {\"class\":\"POSE\"}\n\n");
  EXPECT_EQ(sse_event("{\"a\":1}\r\n"), "data: {\"a\":1}\n\n");
}

TEST(UiSse, StateLinesFollowTheContract) {
  const auto j = nlohmann::json::parse(ui_state_line(false, "no socket"));
  EXPECT_EQ(j["class"], "UI");
  EXPECT_EQ(j["daemon"], "absent");
  EXPECT_EQ(j["detail"], "no socket");
  EXPECT_EQ(nlohmann::json::parse(ui_state_line(true, ""))["daemon"], "connected");
  EXPECT_EQ(nlohmann::json::parse(ui_state_line(false, "bad \xff byte"))["class"], "UI");  // never throws
  EXPECT_EQ(nlohmann::json::parse(ui_dropped_line(7))["dropped"], 7);
}

TEST(UiLiveQueue, LinesComeOutInOrder) {
  LiveQueue q;
  q.push("a");
  q.push("b");
  std::uint64_t dropped = 99;
  EXPECT_EQ(q.pop_all(milliseconds(0), &dropped), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(dropped, 0u);
  EXPECT_TRUE(q.pop_all(milliseconds(0)).empty());
}

TEST(UiLiveQueue, ASlowReaderLosesTheOldestLinesAndIsToldHowMany) {
  LiveQueue q(LiveQueueLimits{3, 1 << 20});
  for (const char* line : {"1", "2", "3", "4", "5"}) q.push(line);
  std::uint64_t dropped = 0;
  EXPECT_EQ(q.pop_all(milliseconds(0), &dropped), (std::vector<std::string>{"3", "4", "5"}));
  EXPECT_EQ(dropped, 2u);
}

TEST(UiLiveQueue, TheByteLimitDropsOldestButKeepsTheNewestLine) {
  LiveQueue q(LiveQueueLimits{100, 10});
  q.push("123456");
  q.push("abcdef");
  std::uint64_t dropped = 0;
  EXPECT_EQ(q.pop_all(milliseconds(0), &dropped), (std::vector<std::string>{"abcdef"}));
  EXPECT_EQ(dropped, 1u);
  q.push(std::string(50, 'x'));  // one line over the limit alone is still delivered
  EXPECT_EQ(q.pop_all(milliseconds(0)).size(), 1u);
}

TEST(UiLiveQueue, CloseWakesAWaitingReader) {
  LiveQueue q;
  std::thread closer([&] { q.close(); });
  EXPECT_TRUE(q.pop_all(std::chrono::hours(1)).empty());  // returns because of close, not the timeout
  closer.join();
  EXPECT_TRUE(q.closed());
  q.push("late");
  EXPECT_TRUE(q.pop_all(milliseconds(0)).empty());
}

}  // namespace
}  // namespace lineloc::tools::ui

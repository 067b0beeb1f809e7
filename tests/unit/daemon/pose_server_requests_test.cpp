// The pose server's requests over a real UNIX socket: VERSION on connect, poll, status, watch, set_pose,
// global, and ERROR for every bad line with the connection kept.
#include <sys/socket.h>

#include "tests/unit/daemon/pose_server_rig.hpp"

namespace lineloc::daemon::testing {
namespace {

using protocol::ErrorMessage;
using protocol::PoseMessage;
using protocol::StatusMessage;

TEST(PoseServer, SendsVersionOnConnect) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  TestClient client(rig.path());
  ASSERT_TRUE(client.connected());
  EXPECT_EQ(client.read_line(),
            "{\"class\":\"VERSION\",\"release\":\"test-1.0\",\"proto_major\":1,\"proto_minor\":1}");
}

TEST(PoseServer, PollAnswersNoPoseYetThenTheLatestPose) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto client = rig.connect();
  client->send("{\"cmd\":\"poll\"}\n");
  EXPECT_EQ(client->read_error(), "no pose yet");
  rig.service.set_latest(pose_with_seq(42));
  client->send("{\"cmd\":\"poll\"}\r\n");
  auto reply = client->read_message();
  ASSERT_TRUE(reply && std::holds_alternative<PoseMessage>(*reply));
  EXPECT_EQ(std::get<PoseMessage>(*reply).seq, 42u);
}

TEST(PoseServer, StatusFillsInClientsAndServerCounters) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto a = rig.connect();
  auto b = rig.connect();
  b->send("nonsense\n");
  EXPECT_NE(b->read_error(), "");
  a->send("{\"cmd\":\"status\"}\n");
  auto reply = a->read_message();
  ASSERT_TRUE(reply && std::holds_alternative<StatusMessage>(*reply));
  const auto& status = std::get<StatusMessage>(*reply);
  EXPECT_EQ(status.clients, 2);
  EXPECT_EQ(status.profile, "sim");
  ASSERT_EQ(status.drivers.size(), 1u);
  EXPECT_EQ(status.server.accepted, 2u);
  EXPECT_EQ(status.server.bad_requests, 1u);
  ASSERT_FALSE(status.queues.empty());
  EXPECT_EQ(status.queues.back().name, "server.publish");
}

TEST(PoseServer, WatchStreamsEveryPublishedPoseUntilDisabled) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto watcher = rig.connect();
  auto other = rig.connect();
  watcher->send("{\"cmd\":\"watch\",\"enable\":true}\n");
  other->send("{\"cmd\":\"watch\"}\n");
  // A status round trip on each makes sure the server has handled the watch lines before poses flow.
  for (auto* c : {watcher.get(), other.get()}) {
    c->send("{\"cmd\":\"status\"}\n");
    auto s = c->read_message();
    ASSERT_TRUE(s && std::holds_alternative<StatusMessage>(*s));
  }
  for (uint64_t seq = 1; seq <= 20; ++seq) ASSERT_TRUE(rig.server->publish(pose_with_seq(seq)));
  for (auto* c : {watcher.get(), other.get()}) {
    for (uint64_t seq = 1; seq <= 20; ++seq) {
      auto m = c->read_message();
      ASSERT_TRUE(m && std::holds_alternative<PoseMessage>(*m));
      EXPECT_EQ(std::get<PoseMessage>(*m).seq, seq);
    }
  }
  watcher->send("{\"cmd\":\"watch\",\"enable\":false}\n");
  watcher->send("{\"cmd\":\"status\"}\n");
  auto s = watcher->read_message();
  ASSERT_TRUE(s && std::holds_alternative<StatusMessage>(*s));
  ASSERT_TRUE(rig.server->publish(pose_with_seq(21)));
  auto m = other->read_message();  // once `other` has it, the fan-out of seq 21 is done
  ASSERT_TRUE(m && std::holds_alternative<PoseMessage>(*m));
  watcher->send("{\"cmd\":\"status\"}\n");
  auto next = watcher->read_message();
  ASSERT_TRUE(next);
  EXPECT_TRUE(std::holds_alternative<StatusMessage>(*next))
      << "a POSE reached a client that stopped watching";
  EXPECT_EQ(rig.server->counters().published, 21u);
}

TEST(PoseServer, SetPoseAndGlobalAnswerNothingWhenAcceptedAndAnErrorWhenRefused) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto client = rig.connect();
  client->send(
      "{\"cmd\":\"set_pose\",\"x\":10,\"y\":-5,\"theta\":1.5,\"sigma_xy\":2}\n{\"cmd\":\"global\"}\n");
  client->send("{\"cmd\":\"status\"}\n");
  auto reply = client->read_message();
  ASSERT_TRUE(reply && std::holds_alternative<StatusMessage>(*reply)) << "an accepted request got a reply";
  const auto requests = rig.service.set_poses();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_DOUBLE_EQ(requests[0].x, 10);
  EXPECT_DOUBLE_EQ(requests[0].y, -5);
  EXPECT_DOUBLE_EQ(*requests[0].theta, 1.5);
  EXPECT_DOUBLE_EQ(requests[0].sigma_xy, 2);
  EXPECT_EQ(rig.service.globals(), 1);

  rig.service.refuse_with("pose (1000, 0) is outside the map");
  client->send("{\"cmd\":\"set_pose\",\"x\":1000,\"y\":0}\n");
  EXPECT_EQ(client->read_error(), "pose (1000, 0) is outside the map");
  client->send("{\"cmd\":\"global\"}\n");
  EXPECT_EQ(client->read_error(), "pose (1000, 0) is outside the map");
}

TEST(PoseServer, BadLinesGetAnErrorAndTheConnectionStillAnswers) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  rig.service.set_latest(pose_with_seq(7));
  auto client = rig.connect();
  auto still_answers = [&client] {
    client->send("{\"cmd\":\"poll\"}\n");
    auto m = client->read_message();
    return m && std::holds_alternative<PoseMessage>(*m) && std::get<PoseMessage>(*m).seq == 7u;
  };

  // A 1 MB line: one ERROR, the rest of the line discarded.
  ASSERT_TRUE(client->send(std::string(1 << 20, 'x') + "\n"));
  EXPECT_NE(client->read_error().find("longer than 4096 bytes"), std::string::npos);
  EXPECT_TRUE(still_answers());

  // Binary garbage: an ERROR per line, each a valid JSON line.
  ASSERT_TRUE(client->send(std::string("\x00\xff\xfe\x01\n\x80\x81{\"\n", 10)));
  EXPECT_NE(client->read_error().find("not JSON"), std::string::npos);
  EXPECT_NE(client->read_error().find("not JSON"), std::string::npos);
  EXPECT_TRUE(still_answers());

  client->send("{\"cmd\":\"poll\"\n");
  EXPECT_NE(client->read_error().find("not JSON (at byte"), std::string::npos);
  client->send("{\"cmd\":\"set_pose\",\"x\":NaN,\"y\":0}\n");
  EXPECT_NE(client->read_error().find("not JSON"), std::string::npos);
  client->send("{\"cmd\":\"set_pose\",\"x\":\"1\",\"y\":\"two\"}\n");
  EXPECT_NE(client->read_error().find("\"x\" must be a number, got string"), std::string::npos);
  client->send("{\"cmd\":\"fly\"}\n");
  EXPECT_NE(client->read_error().find("unknown cmd"), std::string::npos);
  client->send("\n  \n");  // blank lines are ignored, not errors
  EXPECT_TRUE(still_answers());
  EXPECT_TRUE(rig.service.set_poses().empty());
  EXPECT_EQ(rig.server->counters().bad_requests, 7u);
}

TEST(PoseServer, AnswersWhatAClientSentBeforeItShutDownItsSide) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto client = rig.connect();
  client->send("{\"cmd\":\"poll\"}\n{\"cmd\":\"poll\"}");  // the last one unterminated
  ::shutdown(client->fd(), SHUT_WR);
  EXPECT_EQ(client->read_error(), "no pose yet");
  EXPECT_EQ(client->read_error(), "no pose yet");
  EXPECT_TRUE(client->reaches_eof());
  EXPECT_TRUE(eventually([&rig] { return rig.server->clients() == 0; }));
}

TEST(PoseServer, AWatcherThatShutDownItsSideKeepsStreaming) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto client = rig.connect();
  client->send("{\"cmd\":\"watch\"}\n{\"cmd\":\"status\"}\n");
  ::shutdown(client->fd(), SHUT_WR);
  auto status = client->read_message();
  ASSERT_TRUE(status && std::holds_alternative<StatusMessage>(*status));
  ASSERT_TRUE(rig.server->publish(pose_with_seq(1)));
  auto pose = client->read_message();
  ASSERT_TRUE(pose && std::holds_alternative<PoseMessage>(*pose));
  EXPECT_EQ(rig.server->clients(), 1);
}

TEST(PoseServer, CallsOnTickWhileRunning) {
  std::atomic<int> ticks{0};
  ServerOptions options;
  options.on_tick = [&ticks] { ++ticks; };
  options.tick_interval = std::chrono::milliseconds(10);
  RunningServer rig(options);
  ASSERT_TRUE(rig.server) << rig.error;
  EXPECT_TRUE(eventually([&ticks] { return ticks.load() >= 3; }));
}

}  // namespace
}  // namespace lineloc::daemon::testing

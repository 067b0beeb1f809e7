// The pose server's limits: 64 clients (the 65th gets ERROR and EOF), a client that stops reading is dropped
// while the others receive every POSE, and publish() refuses when its hand-over queue is full.
#include "tests/unit/daemon/pose_server_rig.hpp"

namespace lineloc::daemon::testing {
namespace {

using protocol::PoseMessage;

TEST(PoseServerLimits, SixtyFourClientsAndTheNextIsRefused) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  std::vector<std::unique_ptr<TestClient>> clients;
  for (int i = 0; i < protocol::kMaxClients; ++i) {
    clients.push_back(rig.connect());
    ASSERT_TRUE(clients.back()->connected()) << "client " << i;
  }
  EXPECT_EQ(rig.server->clients(), 64);
  TestClient extra(rig.path());
  ASSERT_TRUE(extra.connected());
  EXPECT_NE(extra.read_error().find("too many clients"), std::string::npos);
  EXPECT_TRUE(extra.reaches_eof());
  EXPECT_EQ(rig.server->counters().refused, 1u);
  // The 64 still answer, and a place freed is a place taken.
  clients.front()->send("{\"cmd\":\"poll\"}\n");
  EXPECT_EQ(clients.front()->read_error(), "no pose yet");
  clients.pop_back();
  ASSERT_TRUE(eventually([&rig] { return rig.server->clients() == 63; }));
  auto again = rig.connect();
  again->send("{\"cmd\":\"poll\"}\n");
  EXPECT_EQ(again->read_error(), "no pose yet");
  EXPECT_EQ(rig.server->counters().accepted, 66u);
}

TEST(PoseServerLimits, AClientThatStopsReadingIsDroppedAndTheOthersGetEveryPose) {
  ServerOptions options;
  options.max_client_backlog = 8 * 1024;
  RunningServer rig(options);
  ASSERT_TRUE(rig.server) << rig.error;
  auto slow = rig.connect();
  auto fast = rig.connect();
  for (auto* c : {slow.get(), fast.get()}) {
    c->send("{\"cmd\":\"watch\",\"enable\":true}\n{\"cmd\":\"status\"}\n");
    ASSERT_TRUE(c->read_message());  // STATUS: the watch is in effect
  }
  // Lock-step: publish one, the fast client reads it. The slow one never reads: its kernel buffer fills,
  // then its backlog passes 8 KiB and it is dropped; the fast one must see every seq, in order.
  const uint64_t n = 3000;
  for (uint64_t seq = 1; seq <= n; ++seq) {
    ASSERT_TRUE(rig.server->publish(pose_with_seq(seq)));
    auto m = fast->read_message();
    ASSERT_TRUE(m && std::holds_alternative<PoseMessage>(*m)) << "seq " << seq;
    ASSERT_EQ(std::get<PoseMessage>(*m).seq, seq);
  }
  EXPECT_EQ(rig.server->counters().dropped_slow, 1u);
  EXPECT_EQ(rig.server->clients(), 1);
  // What the slow client gets is a prefix of the stream, then EOF.
  uint64_t seq = 0;
  while (auto line = slow->read_line()) {
    auto m = protocol::parse_server_line(*line);
    ASSERT_TRUE(m.ok() && std::holds_alternative<PoseMessage>(*m)) << *line;
    EXPECT_EQ(std::get<PoseMessage>(*m).seq, ++seq);
  }
  EXPECT_GT(seq, 0u);
  EXPECT_LT(seq, n);
}

TEST(PoseServerLimits, PublishRefusesWhenTheQueueIsFull) {
  TempDir dir;
  FakePoseService service;
  ServerOptions options;
  options.socket_path = dir.path + "/s.sock";
  options.systemd_activation = false;
  options.publish_queue_capacity = 4;
  auto server = PoseServer::create(options, service);
  ASSERT_TRUE(server.ok()) << server.error().message;
  // Not running: nothing takes the poses out.
  for (uint64_t seq = 1; seq <= 4; ++seq) EXPECT_TRUE((*server)->publish(pose_with_seq(seq)));
  EXPECT_FALSE((*server)->publish(pose_with_seq(5)));
  EXPECT_EQ((*server)->counters().published, 4u);
  EXPECT_EQ((*server)->counters().publish_full, 1u);
}

}  // namespace
}  // namespace lineloc::daemon::testing

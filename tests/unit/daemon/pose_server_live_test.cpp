// Protocol v1.1 through the pose server: PARTICLES and GRID reach only the watchers that asked (PARTICLES
// with at most the asked-for samples), a v1.0 watch sees no change, the demand the localization thread reads
// follows the watchers, PARTICLES are rate-limited per client, and a PARTICLES line larger than the backlog
// bound does not get its client dropped as slow.
#include <numeric>

#include "tests/unit/daemon/pose_server_rig.hpp"

namespace lineloc::daemon::testing {
namespace {

using protocol::GridMessage;
using protocol::ParticlesMessage;
using protocol::PoseMessage;
using protocol::StatusMessage;

std::unique_ptr<LiveSnapshot> snapshot(uint64_t scan, int samples, bool grid = true) {
  auto s = std::make_unique<LiveSnapshot>();
  ParticlesMessage p;
  p.t = 1.7e9 + static_cast<double>(scan);
  p.t_mono = static_cast<double>(scan);
  p.scan = scan;
  p.total = 4 * samples;
  for (int i = 0; i < samples; ++i) {
    p.x.push_back(0.01 * i);
    p.y.push_back(-0.02 * i);
    p.theta.push_back(0.001 * i);
    p.w.push_back(1.0 / samples);
  }
  s->particles = std::move(p);
  if (grid) {
    GridMessage g;
    g.t = 1.7e9 + static_cast<double>(scan);
    g.scan = scan;
    g.cell = 0.4;
    g.width = g.height = 2;
    g.origin_x = -0.4;
    g.origin_y = 0.4;
    g.png_base64 = "AAAA";
    s->grid = std::move(g);
  }
  return s;
}

// A status round trip: every request sent before it has been handled.
void sync(TestClient& client) {
  client.send("{\"cmd\":\"status\"}\n");
  auto s = client.read_message();
  ASSERT_TRUE(s && std::holds_alternative<StatusMessage>(*s));
}

TEST(PoseServerLive, OnlyWatchersThatAskedGetParticlesAndGrid) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  EXPECT_FALSE(rig.server->live_demand().any());
  auto asked = rig.connect();
  auto plain = rig.connect();
  asked->send("{\"cmd\":\"watch\",\"enable\":true,\"particles\":10,\"grid\":true}\n");
  plain->send("{\"cmd\":\"watch\",\"enable\":true}\n");
  sync(*asked);
  sync(*plain);
  EXPECT_EQ(rig.server->live_demand().particles, 10);
  EXPECT_TRUE(rig.server->live_demand().grid);

  ASSERT_TRUE(rig.server->publish_live(snapshot(3, 100)));
  ASSERT_TRUE(rig.server->publish(pose_with_seq(1)));

  bool got_particles = false, got_grid = false, got_pose = false;
  while (!(got_particles && got_grid && got_pose)) {
    auto m = asked->read_message();
    ASSERT_TRUE(m);
    if (const auto* p = std::get_if<ParticlesMessage>(&*m)) {
      EXPECT_FALSE(got_particles);
      got_particles = true;
      EXPECT_EQ(p->scan, 3u);
      EXPECT_EQ(p->total, 400);
      EXPECT_LE(p->x.size(), 10u);
      EXPECT_GE(p->x.size(), 1u);
      EXPECT_NEAR(std::accumulate(p->w.begin(), p->w.end(), 0.0), 1.0, 1e-9);
    } else if (const auto* g = std::get_if<GridMessage>(&*m)) {
      EXPECT_FALSE(got_grid);
      got_grid = true;
      EXPECT_EQ(g->scan, 3u);
      EXPECT_EQ(g->png_base64, "AAAA");
    } else {
      ASSERT_TRUE(std::holds_alternative<PoseMessage>(*m));
      got_pose = true;
    }
  }
  // The v1.0 watcher: the POSE, and nothing of the live view before or after it.
  auto first = plain->read_message();
  ASSERT_TRUE(first && std::holds_alternative<PoseMessage>(*first));
  EXPECT_EQ(std::get<PoseMessage>(*first).seq, 1u);
  plain->send("{\"cmd\":\"status\"}\n");
  auto next = plain->read_message();
  ASSERT_TRUE(next);
  EXPECT_TRUE(std::holds_alternative<StatusMessage>(*next)) << "a v1.0 watcher got a v1.1 line";
}

TEST(PoseServerLive, DemandFollowsTheWatchers) {
  RunningServer rig;
  ASSERT_TRUE(rig.server) << rig.error;
  auto a = rig.connect();
  auto b = rig.connect();
  a->send("{\"cmd\":\"watch\",\"particles\":500}\n");
  b->send("{\"cmd\":\"watch\",\"particles\":2000,\"grid\":true}\n");
  sync(*a);
  sync(*b);
  EXPECT_EQ(rig.server->live_demand().particles, 2000);
  EXPECT_TRUE(rig.server->live_demand().grid);
  b.reset();  // disconnects
  EXPECT_TRUE(eventually([&rig] { return rig.server->live_demand().particles == 500; }));
  EXPECT_FALSE(rig.server->live_demand().grid);
  a->send("{\"cmd\":\"watch\",\"particles\":10001}\n");
  EXPECT_EQ(a->read_error(), "watch: \"particles\" must be an integer 0..10000, got 10001");
  EXPECT_EQ(rig.server->live_demand().particles, 500) << "a refused watch changed the demand";
  a->send("{\"cmd\":\"watch\",\"enable\":false,\"particles\":500}\n");
  sync(*a);
  EXPECT_FALSE(rig.server->live_demand().any());
}

TEST(PoseServerLive, ParticlesAreRateLimitedPerClientAndGridIsNot) {
  ServerOptions options;
  options.particles_interval = std::chrono::hours(1);  // so the second PARTICLES cannot be due in this test
  RunningServer rig(options);
  ASSERT_TRUE(rig.server) << rig.error;
  auto client = rig.connect();
  client->send("{\"cmd\":\"watch\",\"particles\":50,\"grid\":true}\n");
  sync(*client);
  ASSERT_TRUE(rig.server->publish_live(snapshot(1, 20)));
  int particles = 0, grids = 0;
  while (particles + grids < 2) {
    auto m = client->read_message();
    ASSERT_TRUE(m);
    particles += std::holds_alternative<ParticlesMessage>(*m);
    grids += std::holds_alternative<GridMessage>(*m);
  }
  EXPECT_EQ(particles, 1);
  ASSERT_TRUE(rig.server->publish_live(snapshot(2, 20)));
  auto m = client->read_message();
  ASSERT_TRUE(m && std::holds_alternative<GridMessage>(*m));
  EXPECT_EQ(std::get<GridMessage>(*m).scan, 2u);
  sync(*client);  // the STATUS comes next: no second PARTICLES within the interval
}

TEST(PoseServerLive, AParticlesLineBeyondTheBacklogBoundDoesNotDropTheClient) {
  RunningServer rig;  // 64 KiB backlog bound, a 16 KiB send buffer
  ASSERT_TRUE(rig.server) << rig.error;
  auto client = rig.connect();
  client->send("{\"cmd\":\"watch\",\"particles\":10000}\n");
  sync(*client);
  ASSERT_TRUE(rig.server->publish_live(snapshot(1, 10000, false)));
  for (uint64_t seq = 1; seq <= 5; ++seq) ASSERT_TRUE(rig.server->publish(pose_with_seq(seq)));
  // The POSE lines may come before or after the PARTICLES line (the server fans POSE out first), but all of
  // them, in order.
  uint64_t next_seq = 1;
  int particles = 0;
  while (next_seq <= 5 || particles == 0) {
    auto line = client->read_line();
    ASSERT_TRUE(line) << "dropped after " << next_seq - 1 << " poses, " << particles << " PARTICLES";
    auto parsed = protocol::parse_server_line(*line);
    ASSERT_TRUE(parsed.ok()) << parsed.error().message;
    if (const auto* p = std::get_if<ParticlesMessage>(&*parsed)) {
      ++particles;
      EXPECT_GT(line->size(), 200'000u);
      EXPECT_EQ(p->x.size(), 10000u);
    } else {
      ASSERT_TRUE(std::holds_alternative<PoseMessage>(*parsed));
      EXPECT_EQ(std::get<PoseMessage>(*parsed).seq, next_seq++);
    }
  }
  EXPECT_EQ(particles, 1);
  EXPECT_EQ(rig.server->counters().dropped_slow, 0u);
}

}  // namespace
}  // namespace lineloc::daemon::testing

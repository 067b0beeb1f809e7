// Server lines: the exact v1 encoding (field names and order of DESIGN.md §5) and parse_server_line back.
#include <gtest/gtest.h>

#include <string>

#include "core/protocol/codec.hpp"

namespace lineloc::protocol {
namespace {

TEST(Encode, VersionIsOneLineInTheDesignOrder) {
  EXPECT_EQ(encode(VersionMessage{"0.1.0"}),
            "{\"class\":\"VERSION\",\"release\":\"0.1.0\",\"proto_major\":1,\"proto_minor\":1}\n");
}

TEST(Encode, PoseFieldsInTheDesignOrder) {
  PoseMessage p;
  p.seq = 7;
  p.t = 1700000000.25;
  p.t_mono = 12.5;
  p.x = 1.5;
  p.y = -2;
  p.theta = 0.25;
  p.cov = {1, 0, 0, 0, 2, 0, 0, 0, 0.5};
  p.source = PoseSource::kOdom;
  p.converged = true;
  p.particles = 500;
  p.neff = 250.5;
  EXPECT_EQ(encode(p),
            "{\"class\":\"POSE\",\"seq\":7,\"t\":1700000000.25,\"t_mono\":12.5,\"frame\":\"map\",\"x\":1.5,"
            "\"y\":-2.0,\"theta\":0.25,\"cov\":[1.0,0.0,0.0,0.0,2.0,0.0,0.0,0.0,0.5],\"source\":\"odom\","
            "\"converged\":true,\"particles\":500,\"neff\":250.5}\n");
  auto back = parse_server_line(encode(p));
  ASSERT_TRUE(back.ok()) << back.error().message;
  const auto& q = std::get<PoseMessage>(*back);
  EXPECT_EQ(q.seq, 7u);
  EXPECT_DOUBLE_EQ(q.t, p.t);
  EXPECT_DOUBLE_EQ(q.t_mono, p.t_mono);
  EXPECT_EQ(q.cov, p.cov);
  EXPECT_EQ(q.source, PoseSource::kOdom);
  EXPECT_TRUE(q.converged);
  EXPECT_EQ(q.particles, 500);
  EXPECT_DOUBLE_EQ(q.neff, 250.5);
}

TEST(Encode, StatusRoundTrips) {
  StatusMessage s;
  s.t = 5;
  s.profile = "sim";
  s.state = "degraded";
  s.drivers.push_back({"pantilt", "sim", "degraded", 2.5, 10, 3, 1, 0, 2, 0.75, "timeout"});
  s.queues.push_back({"odometry", 256, 12, 1});
  s.scans = 4;
  s.last_scan_duration_s = 6.5;
  s.clients = 3;
  s.server.dropped_slow = 2;
  s.pipeline.odometry_increments = 1234;
  s.pipeline.odometry_applied = 1229;
  s.pipeline.odometry_lost = 5;
  s.pipeline.view_retries = 7;
  s.notes.push_back("SCHED_FIFO refused");
  const std::string line = encode(s);
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  EXPECT_EQ(
      line.rfind("{\"class\":\"STATUS\",\"t\":5.0,\"t_mono\":0.0,\"profile\":\"sim\",\"state\":\"degraded\","
                 "\"drivers\":[{\"name\":\"pantilt\"",
                 0),
      0u)
      << line;
  auto back = parse_server_line(line);
  ASSERT_TRUE(back.ok()) << back.error().message;
  const auto& t = std::get<StatusMessage>(*back);
  ASSERT_EQ(t.drivers.size(), 1u);
  EXPECT_EQ(t.drivers[0].name, "pantilt");
  EXPECT_EQ(t.drivers[0].state, "degraded");
  EXPECT_EQ(t.drivers[0].reconnects, 2u);
  EXPECT_DOUBLE_EQ(t.drivers[0].last_data_age_s, 0.75);
  EXPECT_EQ(t.drivers[0].detail, "timeout");
  ASSERT_EQ(t.queues.size(), 1u);
  EXPECT_EQ(t.queues[0].high_water, 12u);
  EXPECT_EQ(t.scans, 4u);
  EXPECT_EQ(t.clients, 3);
  EXPECT_EQ(t.server.dropped_slow, 2u);
  EXPECT_EQ(t.pipeline.odometry_increments, 1234u);
  EXPECT_EQ(t.pipeline.odometry_applied, 1229u);
  EXPECT_EQ(t.pipeline.odometry_lost, 5u);
  EXPECT_EQ(t.pipeline.view_retries, 7u);
  EXPECT_EQ(t.pipeline.sweeps, 0u);
  EXPECT_EQ(t.notes, s.notes);
}

TEST(Encode, ErrorWithInvalidUtf8StaysOneValidLine) {
  const std::string line = encode(ErrorMessage{std::string("bad \xff\xfe bytes\nsecond", 20)});
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  auto back = parse_server_line(line);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_NE(std::get<ErrorMessage>(*back).message.find("bytes\nsecond"), std::string::npos);
}

TEST(ParseServerLine, VersionAndErrors) {
  auto v = parse_server_line(encode(VersionMessage{"9.9"}));
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(std::get<VersionMessage>(*v).release, "9.9");
  EXPECT_EQ(std::get<VersionMessage>(*v).proto_major, 1);
  EXPECT_NE(parse_server_line("{\"class\":\"WHAT\"}").error().message.find("unknown class \"WHAT\""),
            std::string::npos);
  EXPECT_NE(parse_server_line("{\"x\":1}").error().message.find("\"class\" is missing"), std::string::npos);
  EXPECT_NE(parse_server_line("nope").error().message.find("not JSON"), std::string::npos);
  EXPECT_NE(
      parse_server_line(
          R"({"class":"POSE","seq":1,"t":0,"t_mono":0,"x":0,"y":0,"theta":0,"cov":[1],"source":"scan"})")
          .error()
          .message.find("9 numbers"),
      std::string::npos);
  EXPECT_NE(
      parse_server_line(
          R"({"class":"POSE","seq":1,"t":0,"t_mono":0,"x":0,"y":0,"theta":0,"cov":[0,0,0,0,0,0,0,0,0],"source":"gps"})")
          .error()
          .message.find("\"source\""),
      std::string::npos);
}

TEST(ParseServerLine, ExtraKeysOfANewerServerAreIgnored) {
  auto v = parse_server_line(
      R"({"class":"VERSION","release":"1.1","proto_major":1,"proto_minor":1,"features":["x"]})");
  ASSERT_TRUE(v.ok()) << v.error().message;
  EXPECT_EQ(std::get<VersionMessage>(*v).proto_minor, 1);
}

}  // namespace
}  // namespace lineloc::protocol

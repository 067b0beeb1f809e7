// Protocol v1.1 server lines: PARTICLES and GRID, their exact encoding and parse_server_line back, and clear
// errors for malformed ones.
#include <gtest/gtest.h>

#include <string>

#include "core/protocol/codec.hpp"

namespace lineloc::protocol {
namespace {

ParticlesMessage two_particles() {
  ParticlesMessage m;
  m.t = 1700000000.5;
  m.t_mono = 42.25;
  m.scan = 3;
  m.total = 1500;
  m.x = {1.23449, -2};
  m.y = {0.5, 7.0004};
  m.theta = {0.123456, -3.1};
  m.w = {0.25, 0.75};
  return m;
}

TEST(EncodeParticles, FieldsInTheContractOrderAtWirePrecision) {
  EXPECT_EQ(encode(two_particles()),
            "{\"class\":\"PARTICLES\",\"t\":1700000000.5,\"t_mono\":42.25,\"scan\":3,\"total\":1500,"
            "\"x\":[1.234,-2.0],\"y\":[0.5,7.0],\"theta\":[0.1235,-3.1],\"w\":[0.25,0.75]}\n");
}

TEST(EncodeParticles, RoundTrips) {
  const ParticlesMessage m = two_particles();
  auto back = parse_server_line(encode(m));
  ASSERT_TRUE(back.ok()) << back.error().message;
  const auto& p = std::get<ParticlesMessage>(*back);
  EXPECT_DOUBLE_EQ(p.t, m.t);
  EXPECT_DOUBLE_EQ(p.t_mono, m.t_mono);
  EXPECT_EQ(p.scan, 3u);
  EXPECT_EQ(p.total, 1500);
  ASSERT_EQ(p.x.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(p.x[i], m.x[i], 5e-4);
    EXPECT_NEAR(p.y[i], m.y[i], 5e-4);
    EXPECT_NEAR(p.theta[i], m.theta[i], 5e-5);
    EXPECT_DOUBLE_EQ(p.w[i], m.w[i]);
  }
}

TEST(EncodeParticles, EmptySetRoundTrips) {
  ParticlesMessage m;
  m.scan = 1;
  auto back = parse_server_line(encode(m));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(std::get<ParticlesMessage>(*back).x.empty());
}

TEST(ParseParticles, BadFieldsAreNamed) {
  auto error_of = [](const std::string& line) {
    auto r = parse_server_line(line);
    EXPECT_FALSE(r.ok()) << line;
    return r.ok() ? std::string() : r.error().message;
  };
  const std::string head = R"({"class":"PARTICLES","t":1,"t_mono":2,"scan":1,"total":2,)";
  EXPECT_EQ(error_of(head + R"("x":[1,2],"y":[1],"theta":[0,0],"w":[0.5,0.5]})"),
            "PARTICLES: \"x\", \"y\", \"theta\" and \"w\" must have the same length (2, 1, 2, 2)");
  EXPECT_EQ(error_of(head + R"("x":[1,"a"],"y":[1,1],"theta":[0,0],"w":[0.5,0.5]})"),
            "PARTICLES: \"x\"[1] must be a finite number, got string \"a\"");
  EXPECT_EQ(error_of(head + R"("y":[1],"theta":[0],"w":[1]})"),
            "PARTICLES: \"x\" must be an array of numbers");
  EXPECT_NE(error_of(R"({"class":"PARTICLES","t":1,"t_mono":2,"total":0,"x":[],"y":[],"theta":[],"w":[]})")
                .find("\"scan\" is missing"),
            std::string::npos);
}

GridMessage small_grid() {
  GridMessage g;
  g.t = 1700000001.5;
  g.scan = 4;
  g.x = 10.5;
  g.y = -3.25;
  g.theta = 1.5;
  g.cell = 0.4;
  g.width = 201;
  g.height = 201;
  g.origin_x = -40.05;
  g.origin_y = 40.05;
  g.png_base64 = "iVBORw0KGgo=";
  return g;
}

TEST(EncodeGrid, FieldsInTheContractOrder) {
  EXPECT_EQ(
      encode(small_grid()),
      "{\"class\":\"GRID\",\"t\":1700000001.5,\"scan\":4,\"pose\":{\"x\":10.5,\"y\":-3.25,\"theta\":1.5},"
      "\"cell\":0.4,\"width\":201,\"height\":201,\"origin\":[-40.05,40.05],\"png\":\"iVBORw0KGgo=\"}\n");
}

TEST(EncodeGrid, RoundTrips) {
  auto back = parse_server_line(encode(small_grid()));
  ASSERT_TRUE(back.ok()) << back.error().message;
  const auto& g = std::get<GridMessage>(*back);
  EXPECT_EQ(g.scan, 4u);
  EXPECT_DOUBLE_EQ(g.x, 10.5);
  EXPECT_DOUBLE_EQ(g.y, -3.25);
  EXPECT_DOUBLE_EQ(g.theta, 1.5);
  EXPECT_DOUBLE_EQ(g.cell, 0.4);
  EXPECT_EQ(g.width, 201);
  EXPECT_EQ(g.height, 201);
  EXPECT_DOUBLE_EQ(g.origin_x, -40.05);
  EXPECT_DOUBLE_EQ(g.origin_y, 40.05);
  EXPECT_EQ(g.png_base64, "iVBORw0KGgo=");
}

TEST(ParseGrid, BadFieldsAreNamed) {
  auto error_of = [](const std::string& line) {
    auto r = parse_server_line(line);
    EXPECT_FALSE(r.ok()) << line;
    return r.ok() ? std::string() : r.error().message;
  };
  const std::string pose = R"("pose":{"x":0,"y":0,"theta":0},)";
  const std::string tail = R"("width":1,"height":1,"origin":[0,0],"png":""})";
  EXPECT_EQ(error_of(R"({"class":"GRID","t":1,"scan":1,"cell":0.4,)" + tail),
            "GRID: \"pose\" must be an object {x, y, theta}");
  EXPECT_EQ(error_of(R"({"class":"GRID","t":1,"scan":1,"pose":{"x":0,"y":0},"cell":0.4,)" + tail),
            "GRID pose: \"theta\" is missing (a number)");
  EXPECT_EQ(error_of(R"({"class":"GRID","t":1,"scan":1,)" + pose + R"("cell":0,)" + tail),
            "GRID: \"cell\" must be > 0 (metres)");
  EXPECT_EQ(error_of(R"({"class":"GRID","t":1,"scan":1,)" + pose +
                     R"("cell":0.4,"width":1,"height":1,"origin":[0],"png":""})"),
            "GRID: \"origin\" must be [x, y]");
  EXPECT_NE(error_of(R"({"class":"GRID","t":1,"scan":1,)" + pose +
                     R"("cell":0.4,"width":1,"height":1,"origin":[0,0]})")
                .find("\"png\" is missing"),
            std::string::npos);
}

}  // namespace
}  // namespace lineloc::protocol

// parse_request: every v1 request, and a clear error for each kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/protocol/codec.hpp"

namespace lineloc::protocol {
namespace {

std::string request_error(std::string_view line) {
  auto r = parse_request(line);
  EXPECT_FALSE(r.ok()) << line;
  return r.ok() ? std::string() : r.error().message;
}

TEST(ParseRequest, EachCommand) {
  auto watch = parse_request(R"({"cmd":"watch","enable":false})");
  ASSERT_TRUE(watch.ok()) << watch.error().message;
  EXPECT_FALSE(std::get<WatchRequest>(*watch).enable);
  auto watch_default = parse_request(R"({"cmd":"watch"})");
  ASSERT_TRUE(watch_default.ok());
  EXPECT_TRUE(std::get<WatchRequest>(*watch_default).enable);
  EXPECT_TRUE(std::holds_alternative<PollRequest>(*parse_request(R"({"cmd":"poll"})")));
  EXPECT_TRUE(std::holds_alternative<StatusRequest>(*parse_request(R"({"cmd":"status"})")));
  EXPECT_TRUE(std::holds_alternative<GlobalRequest>(*parse_request(R"({"cmd":"global"})")));
  EXPECT_TRUE(std::holds_alternative<PollRequest>(*parse_request("{\"cmd\":\"poll\"}\r")));
}

TEST(ParseRequest, SetPoseWithAndWithoutTheta) {
  auto full =
      parse_request(R"({"cmd":"set_pose","x":1.5,"y":-2,"theta":0.5,"sigma_xy":0.3,"sigma_theta":0.1})");
  ASSERT_TRUE(full.ok()) << full.error().message;
  const auto& r = std::get<SetPoseRequest>(*full);
  EXPECT_DOUBLE_EQ(r.x, 1.5);
  EXPECT_DOUBLE_EQ(r.y, -2);
  ASSERT_TRUE(r.theta.has_value());
  EXPECT_DOUBLE_EQ(*r.theta, 0.5);
  EXPECT_DOUBLE_EQ(r.sigma_xy, 0.3);
  EXPECT_DOUBLE_EQ(r.sigma_theta, 0.1);
  auto bare = parse_request(R"({"cmd":"set_pose","x":3,"y":4})");
  ASSERT_TRUE(bare.ok());
  const auto& b = std::get<SetPoseRequest>(*bare);
  EXPECT_FALSE(b.theta.has_value());
  EXPECT_DOUBLE_EQ(b.sigma_xy, SetPoseRequest{}.sigma_xy);
  auto null_theta = parse_request(R"({"cmd":"set_pose","x":3,"y":4,"theta":null})");
  ASSERT_TRUE(null_theta.ok());
  EXPECT_FALSE(std::get<SetPoseRequest>(*null_theta).theta.has_value());
}

TEST(ParseRequest, UnknownExtraKeysAreIgnored) {
  auto r = parse_request(R"({"cmd":"watch","enable":true,"format":"v1.1-thing","rate":[1,2]})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(std::get<WatchRequest>(*r).enable);
}

TEST(ParseRequest, NotJsonNamesTheByteOffset) {
  const std::string e = request_error(R"({"cmd":"poll",})");
  EXPECT_NE(e.find("not JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("at byte 15"), std::string::npos) << e;
  EXPECT_NE(request_error("").find("not JSON"), std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"poll"} trailing)").find("not JSON"), std::string::npos);
  EXPECT_NE(request_error("{\"x\":NaN}").find("not JSON"), std::string::npos);
  EXPECT_NE(request_error(std::string("\x00\xff\xfe garbage", 11)).find("not JSON"), std::string::npos);
}

TEST(ParseRequest, NotAnObject) {
  EXPECT_NE(request_error("[1,2]").find("must be a JSON object, got an array"), std::string::npos);
  EXPECT_NE(request_error("\"poll\"").find("got string \"poll\""), std::string::npos);
  EXPECT_NE(request_error("42").find("got number 42"), std::string::npos);
}

TEST(ParseRequest, CmdMissingWrongTypeOrUnknown) {
  EXPECT_NE(request_error(R"({"enable":true})").find("no \"cmd\" (one of watch, poll"), std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":7})").find("\"cmd\" must be a string"), std::string::npos);
  const std::string e = request_error(R"({"cmd":"fly"})");
  EXPECT_NE(e.find("unknown cmd \"fly\""), std::string::npos) << e;
  EXPECT_NE(e.find("set_pose"), std::string::npos) << e;
  EXPECT_NE(request_error(R"({"cmd":"POLL"})").find("unknown cmd"), std::string::npos);
}

TEST(ParseRequest, WrongTypes) {
  EXPECT_NE(request_error(R"({"cmd":"watch","enable":1})")
                .find("watch: \"enable\" must be true or false, got number 1"),
            std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"watch","enable":"yes"})").find("got string \"yes\""), std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":"1","y":2})")
                .find("set_pose: \"x\" must be a number, got string"),
            std::string::npos);
  EXPECT_NE(
      request_error(R"({"cmd":"set_pose","x":1,"y":true})").find("\"y\" must be a number, got boolean true"),
      std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":1,"y":[2]})").find("\"y\" must be a number, got an array"),
            std::string::npos);
  EXPECT_NE(
      request_error(R"({"cmd":"set_pose","x":1,"y":2,"theta":"north"})").find("\"theta\" must be a number"),
      std::string::npos);
}

TEST(ParseRequest, MissingAndNonFiniteNumbers) {
  EXPECT_NE(request_error(R"({"cmd":"set_pose","y":2})").find("\"x\" is missing"), std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":2})").find("\"y\" is missing"), std::string::npos);
  // JSON has no NaN or Infinity literals; an overflowing number must not become inf either.
  EXPECT_FALSE(parse_request(R"({"cmd":"set_pose","x":NaN,"y":2})").ok());
  EXPECT_FALSE(parse_request(R"({"cmd":"set_pose","x":Infinity,"y":2})").ok());
  const std::string e = request_error(R"({"cmd":"set_pose","x":1e999,"y":2})");
  EXPECT_TRUE(e.find("finite") != std::string::npos || e.find("JSON") != std::string::npos) << e;
}

TEST(ParseRequest, SigmasMustBePositive) {
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":1,"y":2,"sigma_xy":0})").find("\"sigma_xy\" must be > 0"),
            std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":1,"y":2,"sigma_xy":-1})").find("\"sigma_xy\" must be > 0"),
            std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":1,"y":2,"theta":0,"sigma_theta":0})")
                .find("\"sigma_theta\" must be > 0"),
            std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"set_pose","x":1,"y":2,"sigma_theta":0.1})").find("without \"theta\""),
            std::string::npos);
}

TEST(ParseRequest, EncodeRequestRoundTrips) {
  SetPoseRequest in;
  in.x = -3.25;
  in.y = 7;
  in.theta = 1.0;
  in.sigma_xy = 0.5;
  in.sigma_theta = 0.2;
  const std::string line = encode_request(in);
  ASSERT_EQ(line.back(), '\n');
  auto out = parse_request(std::string_view(line).substr(0, line.size() - 1));
  ASSERT_TRUE(out.ok()) << out.error().message;
  const auto& r = std::get<SetPoseRequest>(*out);
  EXPECT_DOUBLE_EQ(r.x, in.x);
  EXPECT_DOUBLE_EQ(r.y, in.y);
  EXPECT_DOUBLE_EQ(*r.theta, *in.theta);
  EXPECT_DOUBLE_EQ(r.sigma_xy, in.sigma_xy);
  EXPECT_DOUBLE_EQ(r.sigma_theta, in.sigma_theta);
  EXPECT_EQ(encode_request(WatchRequest{false}), "{\"cmd\":\"watch\",\"enable\":false}\n");
  EXPECT_EQ(encode_request(PollRequest{}), "{\"cmd\":\"poll\"}\n");
  EXPECT_EQ(encode_request(GlobalRequest{}), "{\"cmd\":\"global\"}\n");
}

// v1.1: watch "particles" and "grid".
TEST(ParseRequest, WatchParticlesAndGrid) {
  auto plain = parse_request(R"({"cmd":"watch","enable":true})");
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(std::get<WatchRequest>(*plain).particles, 0);
  EXPECT_FALSE(std::get<WatchRequest>(*plain).grid);
  auto both = parse_request(R"({"cmd":"watch","enable":true,"particles":2000,"grid":true})");
  ASSERT_TRUE(both.ok()) << both.error().message;
  EXPECT_EQ(std::get<WatchRequest>(*both).particles, 2000);
  EXPECT_TRUE(std::get<WatchRequest>(*both).grid);
  auto limits = parse_request(R"({"cmd":"watch","particles":10000,"grid":false})");
  ASSERT_TRUE(limits.ok()) << limits.error().message;
  EXPECT_EQ(std::get<WatchRequest>(*limits).particles, 10000);
  auto zero = parse_request(R"({"cmd":"watch","particles":0})");
  ASSERT_TRUE(zero.ok());
  EXPECT_EQ(std::get<WatchRequest>(*zero).particles, 0);
}

TEST(ParseRequest, WatchBadParticlesOrGridNamesTheField) {
  const std::string range = "watch: \"particles\" must be an integer 0..10000, got ";
  EXPECT_EQ(request_error(R"({"cmd":"watch","particles":10001})"), range + "10001");
  EXPECT_EQ(request_error(R"({"cmd":"watch","particles":-1})"), range + "-1");
  EXPECT_EQ(request_error(R"({"cmd":"watch","particles":99999999999999999999})").find(range), 0u);
  EXPECT_EQ(request_error(R"({"cmd":"watch","particles":2.5})"), range + "number 2.5");
  EXPECT_EQ(request_error(R"({"cmd":"watch","particles":"100"})"), range + "string \"100\"");
  EXPECT_EQ(request_error(R"({"cmd":"watch","particles":true})"), range + "boolean true");
  EXPECT_NE(request_error(R"({"cmd":"watch","grid":1})")
                .find("watch: \"grid\" must be true or false, got number 1"),
            std::string::npos);
  EXPECT_NE(request_error(R"({"cmd":"watch","grid":"yes"})").find("\"grid\""), std::string::npos);
}

TEST(EncodeRequest, WatchV11FieldsOnlyWhenAsked) {
  EXPECT_EQ(encode_request(WatchRequest{}), "{\"cmd\":\"watch\",\"enable\":true}\n");
  WatchRequest w;
  w.particles = 500;
  w.grid = true;
  const std::string line = encode_request(w);
  EXPECT_EQ(line, "{\"cmd\":\"watch\",\"enable\":true,\"particles\":500,\"grid\":true}\n");
  auto back = parse_request(line.substr(0, line.size() - 1));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<WatchRequest>(*back).particles, 500);
  EXPECT_TRUE(std::get<WatchRequest>(*back).grid);
}

}  // namespace
}  // namespace lineloc::protocol

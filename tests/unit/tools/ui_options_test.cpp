#include "tools/ui/ui_options.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lineloc::tools::ui {
namespace {

namespace fs = std::filesystem;

class UiOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ui_options_test." + std::to_string(::getpid()));
    fs::create_directories(dir_ / "ui");
    std::ofstream(dir_ / "ui" / "index.html") << "<!doctype html>";
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result<UiConfig> validate(const UiOptions& o) {
    return validate_ui_options(o, dir_ / "ui", "/s.sock", kToken);
  }
  static constexpr const char* kToken = "0123456789abcdef0123456789abcdef";
  fs::path dir_;
};

TEST(UiAddresses, LoopbackIs127Slash8AndColonColon1Only) {
  EXPECT_TRUE(is_loopback_address("127.0.0.1"));
  EXPECT_TRUE(is_loopback_address("127.8.9.10"));
  EXPECT_TRUE(is_loopback_address("::1"));
  EXPECT_FALSE(is_loopback_address("0.0.0.0"));
  EXPECT_FALSE(is_loopback_address("192.168.1.4"));
  EXPECT_FALSE(is_loopback_address("::"));
  EXPECT_FALSE(is_loopback_address("localhost"));  // names are not accepted at all
  EXPECT_FALSE(is_ip_address("localhost"));
  EXPECT_TRUE(is_ip_address("fe80::1"));
}

TEST_F(UiOptionsTest, DefaultsServeLoopbackWithoutAToken) {
  auto c = validate(UiOptions{});
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c->loopback);
  EXPECT_FALSE(c->token_required);
  EXPECT_EQ(c->port, kDefaultPort);
  EXPECT_FALSE(c->map_file.has_value());
  EXPECT_EQ(c->socket, "/s.sock");
}

TEST_F(UiOptionsTest, ANonLoopbackBindNeedsTheRandomTokenUnlessOneIsGiven) {
  UiOptions o;
  o.bind = "0.0.0.0";
  auto c = validate(o);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->token_required);
  EXPECT_EQ(c->token, kToken);
  o.token = "my-own-token-of-20ch";
  c = validate(o);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->token, "my-own-token-of-20ch");
}

TEST_F(UiOptionsTest, BadOptionsAreNamed) {
  UiOptions o;
  o.port = 70000;
  auto c = validate(o);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("--port 70000"), std::string::npos);
  o = UiOptions{};
  o.bind = "example.org";
  c = validate(o);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("--bind example.org"), std::string::npos);
  o = UiOptions{};
  o.token = "short";
  ASSERT_FALSE(validate(o));
  o.token = "has a space in it, no good";
  ASSERT_FALSE(validate(o));
  o = UiOptions{};
  o.map_file = (dir_ / "missing-folder" / "m.yaml").string();
  c = validate(o);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("does not exist"), std::string::npos);
  o.map_file = (dir_ / "ui").string();  // a folder
  ASSERT_FALSE(validate(o));
}

TEST_F(UiOptionsTest, AMapFileThatDoesNotExistYetIsFine) {
  UiOptions o;
  o.map_file = (dir_ / "new.yaml").string();
  auto c = validate(o);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(*c->map_file, dir_ / "new.yaml");
}

TEST_F(UiOptionsTest, AUiFolderWithoutIndexIsRefused) {
  fs::remove(dir_ / "ui" / "index.html");
  auto c = validate(UiOptions{});
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("index.html"), std::string::npos);
}

TEST(UiToken, RandomTokensAre32HexDigitsAndDiffer) {
  auto a = make_random_token(), b = make_random_token();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->size(), 32u);
  EXPECT_EQ(a->find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_NE(*a, *b);
  EXPECT_TRUE(check_token(*a));
}

TEST(UiUrl, Ipv6IsBracketed) {
  EXPECT_EQ(server_url("127.0.0.1", 8321), "http://127.0.0.1:8321/");
  EXPECT_EQ(server_url("::1", 80), "http://[::1]:80/");
}

}  // namespace
}  // namespace lineloc::tools::ui

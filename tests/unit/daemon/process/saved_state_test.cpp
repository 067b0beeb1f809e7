#include "daemon/process/saved_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace lineloc::daemon {
namespace {

SavedState example_state() {
  SavedState s;
  s.x = 12.5;
  s.y = -3.25;
  s.theta = 1.5707963267948966;
  s.cov = {0.04, 0.001, 0.0, 0.001, 0.09, 0.002, 0.0, 0.002, 0.0025};
  s.converged = true;
  s.t_unix = 1718000000.25;
  s.t_mono = 5321.5;
  s.map = {"/usr/share/lineloc/maps/campus.yaml", "fnv1a64:0123456789abcdef"};
  return s;
}

std::string decode_error(const std::string& text) {
  auto s = decode_saved_state(text, "state.json");
  return s.ok() ? "" : s.error().message;
}

// The example state's JSON with `from` replaced by `to` (for one broken field per test).
std::string example_with(const std::string& from, const std::string& to) {
  std::string text = encode_saved_state(example_state());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << text;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SavedState, RoundTripsExactly) {
  const std::string text = encode_saved_state(example_state());
  EXPECT_EQ(text.back(), '\n');
  auto back = decode_saved_state(text, "state.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  const SavedState& s = *back;
  const SavedState e = example_state();
  EXPECT_EQ(s.x, e.x);
  EXPECT_EQ(s.y, e.y);
  EXPECT_EQ(s.theta, e.theta);
  EXPECT_EQ(s.cov, e.cov);
  EXPECT_EQ(s.converged, e.converged);
  EXPECT_EQ(s.t_unix, e.t_unix);
  EXPECT_EQ(s.t_mono, e.t_mono);
  EXPECT_EQ(s.map.path, e.map.path);
  EXPECT_EQ(s.map.digest, e.map.digest);
}

TEST(SavedState, CorruptTextIsAnErrorNamingTheFile) {
  EXPECT_EQ(decode_error(""), "state.json: not valid JSON (corrupt or truncated)");
  const std::string whole = encode_saved_state(example_state());
  EXPECT_EQ(decode_error(whole.substr(0, whole.size() / 2)),
            "state.json: not valid JSON (corrupt or truncated)");
  EXPECT_EQ(decode_error("[1, 2]"), "state.json: not a JSON object");
}

TEST(SavedState, AWrongOrMissingVersionIsRefused) {
  EXPECT_EQ(decode_error(example_with("\"lineloc_state\":1", "\"lineloc_state\":2")),
            "state.json: lineloc_state: version 2 is not supported (this linelocd reads version 1)");
  EXPECT_EQ(decode_error("{\"pose\": {}}"), "state.json: lineloc_state: missing (not a lineloc state file)");
}

TEST(SavedState, EachBadFieldIsNamed) {
  EXPECT_EQ(decode_error(example_with("\"x\":12.5", "\"x\":null")),
            "state.json: pose.x: not a number (null)");
  EXPECT_EQ(decode_error(example_with("\"theta\":", "\"heading\":")), "state.json: pose.theta: missing");
  EXPECT_EQ(decode_error(example_with("\"converged\":true", "\"converged\":1")),
            "state.json: converged: not true or false (1)");
  EXPECT_EQ(decode_error(example_with("[0.04,", "[")), "state.json: covariance: not an array of 9 numbers");
  EXPECT_EQ(decode_error(example_with("[0.04,", "[\"a\",")),
            "state.json: covariance[0]: not a number (\"a\")");
  EXPECT_EQ(decode_error(example_with("[0.04,", "[-0.04,")),
            "state.json: covariance: diagonal entry 0 is negative");
  EXPECT_EQ(decode_error(example_with("[0.04,0.001", "[0.04,0.5"))
                .rfind("state.json: covariance: not symmetric", 0),
            0u);
  EXPECT_EQ(decode_error(example_with("\"t_mono\":5321.5", "\"t_mono\":\"5321\"")),
            "state.json: t_mono: not a number (\"5321\")");
  EXPECT_EQ(decode_error(example_with("\"digest\":\"fnv1a64:0123456789abcdef\"", "\"digest\":\"\"")),
            "state.json: map.digest: not a non-empty string");
}

TEST(SavedState, UnknownKeysAreIgnored) {
  auto s =
      decode_saved_state(example_with("\"converged\":", "\"particles\":500,\"converged\":"), "state.json");
  EXPECT_TRUE(s.ok()) << s.error().message;
}

TEST(SavedState, ValidationNamesANonFiniteField) {
  SavedState s = example_state();
  EXPECT_TRUE(validate_saved_state(s).ok());
  s.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validate_saved_state(s).error().message, "pose.y is NaN");
  s = example_state();
  s.cov[4] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validate_saved_state(s).error().message, "covariance[4] is not finite");
  s = example_state();
  s.map.digest.clear();
  EXPECT_EQ(validate_saved_state(s).error().message, "map: path and digest are required");
}

TEST(CheckSameMap, RefusesAnotherOrAnEditedMap) {
  const SavedState s = example_state();
  EXPECT_TRUE(check_same_map(s, s.map, "state.json").ok());
  EXPECT_TRUE(check_same_map(s, {"/elsewhere/campus.yaml", s.map.digest}, "state.json").ok())
      << "the same map moved is still the same map";
  EXPECT_EQ(
      check_same_map(s, {"/maps/other.yaml", "fnv1a64:fedcba9876543210"}, "state.json").error().message,
      "state.json: saved against map /usr/share/lineloc/maps/campus.yaml (fnv1a64:0123456789abcdef), the "
      "daemon runs /maps/other.yaml (fnv1a64:fedcba9876543210)");
  EXPECT_EQ(
      check_same_map(s, {s.map.path, "fnv1a64:fedcba9876543210"}, "state.json").error().message,
      "state.json: saved against map /usr/share/lineloc/maps/campus.yaml (fnv1a64:0123456789abcdef), which "
      "has changed since (now fnv1a64:fedcba9876543210)");
}

TEST(IdentifyMapFile, TheDigestFollowsTheContent) {
  const std::string dir = ::testing::TempDir();
  const std::string a = dir + "/lineloc_map_a.yaml", b = dir + "/lineloc_map_b.yaml",
                    c = dir + "/lineloc_map_c.yaml";
  std::ofstream(a) << "lineloc_map: 1\nsegments: [[0, 0, 1, 0]]\n";
  std::ofstream(b) << "lineloc_map: 1\nsegments: [[0, 0, 1, 0]]\n";
  std::ofstream(c) << "lineloc_map: 1\nsegments: [[0, 0, 2, 0]]\n";
  auto ia = identify_map_file(a), ib = identify_map_file(b), ic = identify_map_file(c);
  ASSERT_TRUE(ia.ok() && ib.ok() && ic.ok());
  EXPECT_EQ(ia->path, a);
  EXPECT_EQ(ia->digest.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(ia->digest.size(), 8u + 16u);
  EXPECT_EQ(ia->digest, ib->digest);
  EXPECT_NE(ia->digest, ic->digest);
  auto missing = identify_map_file(dir + "/lineloc_no_such_map.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("lineloc_no_such_map.yaml"), std::string::npos);
}

}  // namespace
}  // namespace lineloc::daemon

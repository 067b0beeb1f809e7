#include "core/stereo/stereo_options_yaml.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>

namespace lineloc {
namespace {

Result<StereoOptions> parse_stereo_options(const std::string& text) {
  return stereo_options_from_yaml(YAML::Load(text)["stereo"], "test.yaml");
}

void expect_stereo_error(const std::string& text, const std::string& fragment) {
  auto o = parse_stereo_options(text);
  ASSERT_FALSE(o.ok()) << text;
  EXPECT_NE(o.error().message.find(fragment), std::string::npos) << o.error().message;
}

TEST(StereoOptionsYaml, AbsentSectionGivesValidOutdoorDefaults) {
  auto o = parse_stereo_options("other: 1\n");
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->scale, 0.5);
  EXPECT_EQ(o->disparity.num_disparities, 64);
  EXPECT_EQ(o->disparity.mode, SgbmMode::kSgbm3Way);
  EXPECT_TRUE(validate(*o).ok());
}

TEST(StereoOptionsYaml, ReadsEveryGroup) {
  auto o = parse_stereo_options(
      "stereo:\n  scale: 1.0\n  disparity: {mode: hh, num_disparities: 128, block_size: 7, wls: true, "
      "wls_lambda: 4000, texture_threshold: 2.5}\n  reprojection: {min_range: 3, max_range: 25, stride: 2}\n"
      "  column_fit: {enabled: false, min_run_px: 20, correlation_px: 8}\n");
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_EQ(o->scale, 1.0);
  EXPECT_EQ(o->disparity.mode, SgbmMode::kHH);
  EXPECT_EQ(o->disparity.num_disparities, 128);
  EXPECT_EQ(o->disparity.block_size, 7);
  EXPECT_TRUE(o->disparity.wls);
  EXPECT_EQ(o->disparity.wls_lambda, 4000.0);
  EXPECT_EQ(o->disparity.texture_threshold, 2.5);
  EXPECT_EQ(o->reprojection.min_range, 3.0);
  EXPECT_EQ(o->reprojection.stride, 2);
  EXPECT_FALSE(o->column_fit.enabled);
  EXPECT_EQ(o->column_fit.min_run_px, 20);
  EXPECT_EQ(o->column_fit.correlation_px, 8.0);
}

TEST(StereoOptionsYaml, ErrorsNameTheLineAndKeyPath) {
  expect_stereo_error("stereo:\n  disparity:\n    blok_size: 5\n",
                      "test.yaml:3: stereo.disparity.blok_size: unknown key");
  expect_stereo_error("stereo:\n  colour: true\n", "stereo.colour: unknown key");
  expect_stereo_error("stereo:\n  disparity: {block_size: five}\n",
                      "stereo.disparity.block_size: 'five' is not a valid");
  expect_stereo_error("stereo:\n  disparity: {mode: bm}\n", "unknown mode 'bm'");
  expect_stereo_error("stereo:\n  disparity: {num_disparities: 50}\n", "stereo.disparity.num_disparities");
  expect_stereo_error("stereo:\n  scale: 0.3\n", "stereo.scale");
  expect_stereo_error("stereo:\n  disparity: {texture_threshold: -0.5}\n",
                      "stereo.disparity.texture_threshold");
  expect_stereo_error("stereo:\n  reprojection: {min_range: 5, max_range: 4}\n",
                      "stereo.reprojection.max_range");
  expect_stereo_error("stereo:\n  column_fit: {min_run_px: 1}\n", "stereo.column_fit.min_run_px");
  expect_stereo_error("stereo:\n  column_fit: {max_rms: 1}\n", "stereo.column_fit.max_rms: unknown key");
  expect_stereo_error("stereo:\n  disparity: [1, 2]\n", "stereo.disparity: expected a mapping");
  expect_stereo_error("stereo:\n  scale: [1]\n", "stereo.scale: expected a scalar");
}

TEST(StereoOptionsYaml, FileErrors) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  auto missing = load_stereo_options(dir / "no_such_stereo.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("cannot read"), std::string::npos);
  std::ofstream(dir / "broken_stereo.yaml") << "stereo: {scale: [\n";
  auto broken = load_stereo_options(dir / "broken_stereo.yaml");
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().message.find("malformed YAML"), std::string::npos);
}

}  // namespace
}  // namespace lineloc

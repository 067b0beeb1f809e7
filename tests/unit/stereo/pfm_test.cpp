#include "core/stereo/pfm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

namespace lineloc {
namespace {

std::filesystem::path pfm_temp_file(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST(Pfm, RoundTripKeepsValuesInfAndRowOrder) {
  cv::Mat d(3, 4, CV_32FC1);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) d.at<float>(y, x) = static_cast<float>(y * 10 + x) + 0.25f;
  }
  d.at<float>(0, 1) = std::numeric_limits<float>::infinity();
  const auto path = pfm_temp_file("roundtrip.pfm");
  ASSERT_TRUE(write_pfm(path, d).ok());
  auto back = read_pfm(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), d.size());
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) ASSERT_EQ(back->at<float>(y, x), d.at<float>(y, x));
  }
  // On disk the bottom row comes first, little endian (scale -1).
  std::ifstream in(path, std::ios::binary);
  std::string header[4];
  in >> header[0] >> header[1] >> header[2] >> header[3];
  EXPECT_EQ(header[0], "Pf");
  EXPECT_EQ(header[3], "-1.0");
  in.get();
  float first = 0;
  in.read(reinterpret_cast<char*>(&first), 4);
  EXPECT_EQ(first, 20.25f);
}

TEST(Pfm, ReadsBigEndianFiles) {
  std::string bytes = "Pf\n2 1\n1.0\n";
  for (float v : {1.5f, -2.0f}) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<char>((u >> shift) & 0xff));
  }
  const auto path = pfm_temp_file("big.pfm");
  write_bytes(path, bytes);
  auto d = read_pfm(path);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->at<float>(0, 0), 1.5f);
  EXPECT_EQ(d->at<float>(0, 1), -2.0f);
}

TEST(Pfm, MalformedFilesAreErrorsNamingTheProblem) {
  auto expect_error = [](const std::string& name, const std::string& bytes, const std::string& fragment) {
    const auto path = pfm_temp_file(name);
    write_bytes(path, bytes);
    auto d = read_pfm(path);
    ASSERT_FALSE(d.ok()) << name;
    EXPECT_NE(d.error().message.find(name), std::string::npos) << d.error().message;
    EXPECT_NE(d.error().message.find(fragment), std::string::npos) << d.error().message;
  };
  expect_error("magic.pfm", "P5\n2 2\n255\n", "not a PFM");
  expect_error("colour.pfm", "PF\n2 2\n-1.0\n", "colour");
  expect_error("size.pfm", "Pf\n0 2\n-1.0\n", "out of range");
  expect_error("nosize.pfm", "Pf\nwide\n", "width height");
  expect_error("scale.pfm", "Pf\n2 2\nabc\n", "not a number");
  expect_error("zero.pfm", "Pf\n2 2\n0\n", "non-zero");
  expect_error("short.pfm", std::string("Pf\n2 2\n-1.0\n") + std::string(12, '\0'), "truncated");
  auto missing = read_pfm(pfm_temp_file("does_not_exist.pfm"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

TEST(Pfm, WriteRejectsNonFloatImages) {
  cv::Mat u8(2, 2, CV_8UC1, cv::Scalar(1));
  EXPECT_FALSE(write_pfm(pfm_temp_file("u8.pfm"), u8).ok());
  EXPECT_FALSE(write_pfm(pfm_temp_file("no/such/dir/x.pfm"), cv::Mat(2, 2, CV_32FC1, cv::Scalar(1))).ok());
}

}  // namespace
}  // namespace lineloc

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/camera/raw_frame_file.hpp"

namespace lineloc {
namespace {

std::span<const uint8_t> bytes_of_string(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST(Xb3RawFrameFile, HeaderWithCommentParses) {
  const std::string head = "P6\n# recorded by lineloc\n1280 960\n255\n\x01\x02";
  auto h = parse_raw_frame_header(bytes_of_string(head));
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h->coding, ColourCoding::kRgb8);
  EXPECT_EQ(h->width, 1280);
  EXPECT_EQ(h->height, 960);
  EXPECT_EQ(h->header_bytes, head.size() - 2);
}

TEST(Xb3RawFrameFile, SixteenBitNeedsMaxval65535) {
  auto good = parse_raw_frame_header(bytes_of_string(raw_frame_header(ColourCoding::kRaw16, 640, 480)));
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good->coding, ColourCoding::kRaw16);
  auto bad = parse_raw_frame_header(bytes_of_string("P5\n640 480\n255\n"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("maxval 65535"), std::string::npos);
  EXPECT_FALSE(parse_raw_frame_header(bytes_of_string("P3\n2 2\n255\n")).ok());
}

TEST(Xb3RawFrameFile, WriteThenReadKeepsTheBytes) {
  const auto dir = std::filesystem::temp_directory_path() / "xb3_raw_frame_file_test";
  std::filesystem::create_directories(dir);
  std::vector<uint8_t> raw(4 * 2 * 2);
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<uint8_t>(255 - i);
  ASSERT_TRUE(write_raw_frame_file(dir / "f.pgm", ColourCoding::kMono16, 4, 2, raw).ok());
  auto back = read_raw_frame_file(dir / "f.pgm");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->bytes, raw);
  EXPECT_FALSE(write_raw_frame_file(dir / "g.pgm", ColourCoding::kMono16, 4, 3, raw).ok());  // wrong size
  std::filesystem::remove_all(dir);
}

TEST(Xb3RawFrameFile, FrameIndexRoundTripsAndNamesBadLines) {
  const auto dir = std::filesystem::temp_directory_path() / "xb3_frame_index_test";
  std::filesystem::create_directories(dir);
  const std::vector<FrameEntry> frames = {{1.25, 0, 0, 0.0, 20.0, dir / "frames/000000.ppm"},
                                          {1.5, 0, 1, 60.0, 20.0, dir / "frames/000001.ppm"}};
  ASSERT_TRUE(write_frame_index(dir, frames).ok());
  auto back = read_frame_index(dir);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[1].image, dir / "frames/000001.ppm");
  EXPECT_DOUBLE_EQ((*back)[1].pan_deg, 60.0);
  std::ofstream(dir / "frames.txt") << "1.0 0 0 0 20 a.ppm\n0.5 0 1 0 20 b.ppm\n";
  auto bad = read_frame_index(dir);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("frames.txt:2: time goes backwards"), std::string::npos)
      << bad.error().message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lineloc

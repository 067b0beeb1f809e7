#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "core/session/session.hpp"

namespace lineloc {
namespace {
namespace fs = std::filesystem;

template <typename T>
void put(std::string& out, T v) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(v);
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

class PlyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "lineloc_ply_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }
  // Expects read_ply to fail with a message containing each of `parts`.
  void expect_error(const fs::path& path, std::initializer_list<std::string> parts) {
    auto scan = read_ply(path);
    ASSERT_FALSE(scan.ok()) << path << " loaded";
    for (const std::string& part : parts) {
      EXPECT_NE(scan.error().message.find(part), std::string::npos)
          << "'" << part << "' missing from: " << scan.error().message;
    }
  }
  fs::path dir_;
};

OmniScan sample_scan() {
  OmniScan scan;
  scan.points = {{1.0f, -2.5f, 0.125f, 0.75f}, {1e-7f, 3.14159274f, -100.0f, 0.0f}, {0, 0, 0, 1.0f}};
  return scan;
}

void expect_same_points(const OmniScan& a, const OmniScan& b, bool with_building) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x) << i;
    EXPECT_EQ(a.points[i].y, b.points[i].y) << i;
    EXPECT_EQ(a.points[i].z, b.points[i].z) << i;
    EXPECT_EQ(b.points[i].building, with_building ? a.points[i].building : 1.0f) << i;
  }
}

TEST_F(PlyFileTest, RoundTripAllEncodings) {
  const OmniScan scan = sample_scan();
  for (PlyEncoding enc : {PlyEncoding::kAscii, PlyEncoding::kBinaryLittleEndian}) {
    for (bool building : {true, false}) {
      const fs::path path = dir_ / "rt.ply";
      ASSERT_TRUE(write_ply(path, scan, enc, building).ok());
      auto back = read_ply(path);
      ASSERT_TRUE(back.ok()) << back.error().message;
      SCOPED_TRACE(testing::Message()
                   << "binary=" << (enc == PlyEncoding::kBinaryLittleEndian) << " building=" << building);
      expect_same_points(scan, *back, building);
    }
  }
}

TEST_F(PlyFileTest, EmptyScanRoundTrips) {
  ASSERT_TRUE(write_ply(dir_ / "e.ply", OmniScan{}, PlyEncoding::kBinaryLittleEndian, true).ok());
  auto back = read_ply(dir_ / "e.ply");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->points.empty());
}

TEST_F(PlyFileTest, WriteRejectsWhatReadWouldReject) {
  OmniScan scan;
  scan.points = {{std::nanf(""), 0, 0, 1}};
  EXPECT_FALSE(write_ply(dir_ / "w.ply", scan, PlyEncoding::kAscii, true).ok());
  scan.points = {{0, 0, 0, 1.5f}};
  EXPECT_FALSE(write_ply(dir_ / "w.ply", scan, PlyEncoding::kAscii, true).ok());
  EXPECT_TRUE(write_ply(dir_ / "w.ply", scan, PlyEncoding::kAscii, false).ok());  // building not written
}

TEST_F(PlyFileTest, AsciiWithExtraPropertiesCommentsCrlfAndOtherElements) {
  const auto path = write("extra.ply",
                          "ply\r\n"
                          "format ascii 1.0\r\n"
                          "comment made by hand\r\n"
                          "obj_info test\r\n"
                          "element camera 1\r\n"
                          "property float fx\r\n"
                          "element vertex 2\r\n"
                          "property uchar red\r\n"
                          "property double x\r\n"
                          "property float y\r\n"
                          "property list uchar int neighbours\r\n"
                          "property float z\r\n"
                          "property float building\r\n"
                          "property short label\r\n"
                          "element face 1\r\n"
                          "property list uchar int vertex_indices\r\n"
                          "end_header\r\n"
                          "525.5\r\n"
                          "255 1.5 2.5 2 7 8 3.5 0.25 -3\r\n"
                          "0 -1 -2 0 -3 1 12\r\n"
                          "3 0 1 1\r\n");
  auto scan = read_ply(path);
  ASSERT_TRUE(scan.ok()) << scan.error().message;
  ASSERT_EQ(scan->points.size(), 2u);
  EXPECT_EQ(scan->points[0].x, 1.5f);
  EXPECT_EQ(scan->points[0].y, 2.5f);
  EXPECT_EQ(scan->points[0].z, 3.5f);
  EXPECT_EQ(scan->points[0].building, 0.25f);
  EXPECT_EQ(scan->points[1].x, -1.0f);
  EXPECT_EQ(scan->points[1].z, -3.0f);
  EXPECT_EQ(scan->points[1].building, 1.0f);
}

// Binary vertex: uchar red, green, blue; float x; double nx; float y, z; int16 label; uint32 id; float
// building, followed by a face element with a list: the skipping has to count every byte right.
std::string binary_with_extras(int vertices_declared, int vertices_written, bool with_face) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\ncomment extras\n"
      "element vertex " +
      std::to_string(vertices_declared) +
      "\nproperty uchar red\nproperty uchar green\nproperty uint8 blue\nproperty float x\nproperty double "
      "nx\n"
      "property float32 y\nproperty float z\nproperty int16 label\nproperty uint id\nproperty float "
      "building\n";
  if (with_face) s += "element face 1\nproperty list uchar uint vertex_indices\n";
  s += "end_header\n";
  for (int i = 0; i < vertices_written; ++i) {
    put<std::uint8_t>(s, 200), put<std::uint8_t>(s, 10), put<std::uint8_t>(s, 0);
    put<float>(s, 1.25f * i);
    put<double>(s, 0.5);
    put<float>(s, -2.0f * i);
    put<float>(s, 0.5f);
    put<std::int16_t>(s, -7);
    put<std::uint32_t>(s, 4000000000u);
    put<float>(s, 0.125f * i);
  }
  if (with_face) {
    put<std::uint8_t>(s, 3);
    for (std::uint32_t v : {0u, 1u, 2u}) put<std::uint32_t>(s, v);
  }
  return s;
}

TEST_F(PlyFileTest, BinaryWithExtraPropertiesAndTrailingElement) {
  auto scan = read_ply(write("bx.ply", binary_with_extras(3, 3, true)));
  ASSERT_TRUE(scan.ok()) << scan.error().message;
  ASSERT_EQ(scan->points.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scan->points[i].x, 1.25f * i);
    EXPECT_EQ(scan->points[i].y, -2.0f * i);
    EXPECT_EQ(scan->points[i].z, 0.5f);
    EXPECT_EQ(scan->points[i].building, 0.125f * i);
  }
}

TEST_F(PlyFileTest, ElementWithoutPropertiesHoldsNoData) {
  // A huge count of an empty element must not be iterated (it would take forever and read nothing).
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement marker 18446744073709551615\nelement vertex 1\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (float v : {1.0f, 2.0f, 3.0f}) put(s, v);
  auto scan = read_ply(write("empty_element.ply", s));
  ASSERT_TRUE(scan.ok()) << scan.error().message;
  ASSERT_EQ(scan->points.size(), 1u);
  EXPECT_EQ(scan->points[0].z, 3.0f);
}

TEST_F(PlyFileTest, BinaryTruncatedBody) {
  std::string bytes = binary_with_extras(3, 3, false);
  bytes.resize(bytes.size() - 2);  // cut into the last vertex
  expect_error(write("trunc.ply", bytes), {"trunc.ply", "vertex 2", "truncated"});
}

TEST_F(PlyFileTest, BinaryCountTooHighOrTooLow) {
  expect_error(write("high.ply", binary_with_extras(4, 3, false)), {"high.ply", "vertex 3", "truncated"});
  expect_error(write("low.ply", binary_with_extras(2, 3, false)),
               {"low.ply", "bytes after the last element"});
}

TEST_F(PlyFileTest, BinaryNaNAndBuildingOutOfRange) {
  std::string nan_file =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (float v : {1.0f, 2.0f, 3.0f, 4.0f, std::numeric_limits<float>::quiet_NaN(), 6.0f}) put(nan_file, v);
  expect_error(write("nan.ply", nan_file), {"nan.ply", "vertex 1", "y is NaN"});

  std::string building =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\n"
      "property float x\nproperty float y\nproperty float z\nproperty float building\nend_header\n";
  for (float v : {1.0f, 2.0f, 3.0f, 1.5f}) put(building, v);
  expect_error(write("b.ply", building), {"b.ply", "vertex 0", "outside [0, 1]"});
}

TEST_F(PlyFileTest, BigEndianIsRejectedClearly) {
  expect_error(write("be.ply",
                     "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n"),
               {"be.ply:2:", "binary_big_endian", "not supported"});
}

const char* kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "property float building\nend_header\n";  // body starts on line 9

TEST_F(PlyFileTest, AsciiTruncated) {
  expect_error(write("t.ply", std::string(kAsciiHeader) + "1 2 3 1\n4 5 6 0.5\n"),
               {"t.ply", "after 2 of 3 vertex", "truncated"});
}

TEST_F(PlyFileTest, AsciiTooManyLines) {
  expect_error(write("m.ply", std::string(kAsciiHeader) + "1 2 3 1\n4 5 6 0.5\n1 1 1 1\n2 2 2 1\n"),
               {"m.ply:12:", "data after the last element"});
}

TEST_F(PlyFileTest, AsciiWrongValueCountOnALine) {
  expect_error(write("few.ply", std::string(kAsciiHeader) + "1 2 3 1\n4 5 6\n7 8 9 1\n"),
               {"few.ply:10:", "vertex 1", "too few values"});
  expect_error(write("many.ply", std::string(kAsciiHeader) + "1 2 3 1 9\n4 5 6 1\n7 8 9 1\n"),
               {"many.ply:9:", "vertex 0", "expected 4 values, found 5"});
}

TEST_F(PlyFileTest, AsciiNonNumericNaNAndBuildingRange) {
  expect_error(write("nn.ply", std::string(kAsciiHeader) + "1 2 3 1\n4 five 6 1\n7 8 9 1\n"),
               {"nn.ply:10:", "vertex 1", "property 'y'", "'five' is not a number"});
  expect_error(write("nan.ply", std::string(kAsciiHeader) + "1 2 3 1\n4 5 6 1\nnan 8 9 1\n"),
               {"nan.ply:11:", "vertex 2", "NaN"});
  expect_error(write("bld.ply", std::string(kAsciiHeader) + "1 2 3 -0.1\n4 5 6 1\n7 8 9 1\n"),
               {"bld.ply:9:", "vertex 0", "building", "outside [0, 1]"});
  expect_error(write("inf.ply", std::string(kAsciiHeader) + "1 2 3 1\n4 5 1e39 1\n7 8 9 1\n"),
               {"inf.ply:10:", "vertex 1", "z", "not a finite float"});
}

TEST_F(PlyFileTest, HeaderProblems) {
  expect_error(dir_ / "missing.ply", {"missing.ply", "cannot open"});
  expect_error(write("notply.ply", "PLY?\n"), {"notply.ply:1:", "not a PLY file"});
  expect_error(write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 0\n"),
               {"noend.ply", "no end_header"});
  expect_error(write("noxyz.ply",
                     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                     "end_header\n1 2\n"),
               {"noxyz.ply", "lacks property x, y or z"});
  expect_error(write("novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"),
               {"novertex.ply", "no element vertex"});
  expect_error(write("badtype.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty half x\nend_header\n"),
               {"badtype.ply:4:", "unknown property type 'half'"});
  expect_error(write("badcount.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n"),
               {"badcount.ply:3:", "COUNT"});
  expect_error(write("version.ply", "ply\nformat ascii 2.0\nend_header\n"),
               {"version.ply:2:", "version 2.0"});
}

}  // namespace
}  // namespace lineloc

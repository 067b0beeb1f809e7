#include "core/stereo/pfm.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace lineloc {

namespace {

constexpr int kMaxSide = 1 << 15;

uint32_t byteswap32(uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

}  // namespace

Status write_pfm(const std::filesystem::path& path, const cv::Mat& image) {
  if (image.type() != CV_32FC1 || image.empty()) {
    return Error{path.string() + ": PFM output needs a non-empty one-channel float image"};
  }
  std::filesystem::path tmp = path;
  tmp.replace_filename("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return Error{path.string() + ": cannot write (" + std::strerror(errno) + ")"};
    out << "Pf\n" << image.cols << " " << image.rows << "\n-1.0\n";
    std::vector<uint32_t> row(static_cast<size_t>(image.cols));
    for (int y = image.rows - 1; y >= 0; --y) {
      std::memcpy(row.data(), image.ptr<float>(y), row.size() * sizeof(float));
      if constexpr (std::endian::native == std::endian::big) {
        for (uint32_t& v : row) v = byteswap32(v);
      }
      out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * 4));
    }
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return Error{path.string() + ": write failed"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Error{path.string() + ": cannot replace the file: " + ec.message()};
  }
  return ok_status();
}

Result<cv::Mat> read_pfm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open (" + std::strerror(errno) + ")"};
  const std::string name = path.string();
  std::string magic;
  in >> magic;
  if (magic == "PF") return Error{name + ": colour PFM (PF); a disparity map is one-channel (Pf)"};
  if (magic != "Pf") return Error{name + ": not a PFM file (expected the header 'Pf')"};
  long long width = 0, height = 0;
  std::string scale_text;
  if (!(in >> width >> height)) return Error{name + ": PFM header: expected 'width height'"};
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    return Error{name + ": PFM header: size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is out of range (1.." + std::to_string(kMaxSide) + ")"};
  }
  if (!(in >> scale_text)) return Error{name + ": PFM header: missing the scale"};
  double scale = 0;
  try {
    size_t used = 0;
    scale = std::stod(scale_text, &used);
    if (used != scale_text.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    return Error{name + ": PFM header: scale '" + scale_text + "' is not a number"};
  }
  if (scale == 0 || !std::isfinite(scale)) return Error{name + ": PFM header: scale must be finite and non-zero"};
  // Exactly one whitespace byte separates the header from the data.
  if (!std::isspace(in.get())) return Error{name + ": PFM header: no separator before the data"};
  const bool little = scale < 0;
  const bool swap = little != (std::endian::native == std::endian::little);
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), CV_32FC1);
  for (int y = image.rows - 1; y >= 0; --y) {
    auto* row = image.ptr<uint32_t>(y);
    in.read(reinterpret_cast<char*>(row), static_cast<std::streamsize>(width * 4));
    if (in.gcount() != width * 4) {
      return Error{name + ": PFM data truncated (" + std::to_string(width * height * 4) + " bytes expected)"};
    }
    if (swap) {
      for (long long x = 0; x < width; ++x) row[x] = byteswap32(row[x]);
    }
  }
  return image;
}

}  // namespace lineloc

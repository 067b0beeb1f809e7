#include "core/camera/camera_description.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace lineloc {
namespace {

Error key_error(const std::string& where, const char* key, const std::string& reason) {
  return Error{where + ": " + key + ": " + reason};
}

// A matrix node as CV_64F of the given shape (cols < 0: any column count); "" when it fits.
std::string read_matrix(const cv::FileNode& node, int rows, int cols, cv::Mat& out) {
  if (node.empty() || node.isNone()) return "missing";
  if (!node.isMap()) return "expected an opencv-matrix";
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception& e) {
    return std::string("not a matrix (") + e.err + ")";
  }
  if (m.empty()) return "empty matrix";
  if (m.channels() != 1) return "expected a one-channel matrix";
  m.convertTo(out, CV_64F);
  if (out.rows != rows || (cols >= 0 && out.cols != cols)) {
    std::ostringstream s;
    s << "expected " << rows << "x" << (cols < 0 ? std::string("N") : std::to_string(cols)) << ", got "
      << out.rows << "x" << out.cols;
    return s.str();
  }
  for (auto it = out.begin<double>(); it != out.end<double>(); ++it) {
    if (!std::isfinite(*it)) return "non-finite entry";
  }
  return "";
}

std::string check_rotation(const Eigen::Matrix3d& r) {
  const double orth = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-4 || std::abs(r.determinant() - 1.0) > 1e-4) return "not a rotation (R^T R != I or det != 1)";
  return "";
}

std::string read_isometry(const cv::FileNode& node, std::optional<Eigen::Isometry3d>& out) {
  if (node.empty() || node.isNone()) return "";  // optional
  cv::Mat m;
  if (std::string e = read_matrix(node, 4, 4, m); !e.empty()) return e;
  Eigen::Matrix4d e4;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e4(r, c) = m.at<double>(r, c);
  if (std::abs(e4(3, 0)) + std::abs(e4(3, 1)) + std::abs(e4(3, 2)) > 1e-9 || std::abs(e4(3, 3) - 1) > 1e-9) {
    return "last row must be 0 0 0 1";
  }
  if (std::string e = check_rotation(e4.topLeftCorner<3, 3>()); !e.empty()) return e;
  out = Eigen::Isometry3d(e4);
  return "";
}

std::string read_string(const cv::FileNode& node, std::string& out) {
  if (node.empty() || node.isNone()) return "";
  if (!node.isString()) return "expected a string";
  out = static_cast<std::string>(node);
  return "";
}

cv::Mat to_mat(const Eigen::Isometry3d& t) {
  cv::Mat m(4, 4, CV_64F);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.at<double>(r, c) = t.matrix()(r, c);
  return m;
}

}  // namespace

const char* to_string(StereoPair pair) { return pair == StereoPair::kWide ? "wide" : "narrow"; }

const char* to_string(BayerTile tile) {
  switch (tile) {
    case BayerTile::kGBRG:
      return "GBRG";
    case BayerTile::kGRBG:
      return "GRBG";
    case BayerTile::kRGGB:
      return "RGGB";
    case BayerTile::kBGGR:
      return "BGGR";
  }
  return "?";
}

std::optional<StereoPair> parse_stereo_pair(std::string_view text) {
  if (text == "wide") return StereoPair::kWide;
  if (text == "narrow") return StereoPair::kNarrow;
  return std::nullopt;
}

std::optional<BayerTile> parse_bayer_tile(std::string_view text) {
  for (BayerTile t : {BayerTile::kGBRG, BayerTile::kGRBG, BayerTile::kRGGB, BayerTile::kBGGR}) {
    if (text == to_string(t)) return t;
  }
  return std::nullopt;
}

int opencv_bayer_to_bgr(BayerTile tile) {
  switch (tile) {
    case BayerTile::kGBRG:
      return cv::COLOR_BayerGR2BGR;
    case BayerTile::kGRBG:
      return cv::COLOR_BayerGB2BGR;
    case BayerTile::kRGGB:
      return cv::COLOR_BayerBG2BGR;
    case BayerTile::kBGGR:
      return cv::COLOR_BayerRG2BGR;
  }
  return cv::COLOR_BayerGR2BGR;
}

PairSensors sensors_of(StereoPair pair) {
  return pair == StereoPair::kWide ? PairSensors{Sensor::kLeft, Sensor::kRight}
                                   : PairSensors{Sensor::kMiddle, Sensor::kRight};
}

Status validate_camera_description(const CameraDescription& c, const std::string& where) {
  if (c.image_size.width <= 0 || c.image_size.height <= 0) {
    return key_error(where, "image_size", "width and height must be positive");
  }
  for (const auto& [name, k] : {std::pair{"K1", &c.K1}, std::pair{"K2", &c.K2}}) {
    const cv::Matx33d& m = *k;
    if (!(m(0, 0) > 0) || !(m(1, 1) > 0) || m(2, 0) != 0 || m(2, 1) != 0 || m(2, 2) != 1) {
      return key_error(where, name, "not a camera matrix (fx, fy > 0 and last row 0 0 1)");
    }
  }
  for (const auto& [name, d] : {std::pair{"D1", &c.D1}, std::pair{"D2", &c.D2}}) {
    const int n = static_cast<int>(d->total());
    if (d->rows > 1 && d->cols > 1) return key_error(where, name, "expected a 1xN vector");
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
      return key_error(where, name, "expected 4, 5, 8, 12 or 14 coefficients, got " + std::to_string(n));
    }
  }
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = c.R(i, j);
  if (std::string e = check_rotation(r); !e.empty()) return key_error(where, "R", e);
  if (!(c.baseline() > 1e-3) || !(c.baseline() < 10)) {
    return key_error(where, "T", "baseline must be between 1 mm and 10 m");
  }
  if (c.sensor_bytes.size() != 2 && c.sensor_bytes.size() != 3) {
    return key_error(where, "sensor_bytes", "expected 3 entries (RGB8) or 2 (RAW16/MONO16)");
  }
  for (size_t i = 0; i < c.sensor_bytes.size(); ++i) {
    for (size_t j = i + 1; j < c.sensor_bytes.size(); ++j) {
      if (c.sensor_bytes[i] == c.sensor_bytes[j]) {
        return key_error(where, "sensor_bytes",
                         std::string("sensor ") + to_string(c.sensor_bytes[i]) + " named twice");
      }
    }
  }
  const PairSensors ps = sensors_of(c.pair);
  const auto has = [&](Sensor s) {
    return std::find(c.sensor_bytes.begin(), c.sensor_bytes.end(), s) != c.sensor_bytes.end();
  };
  if (!has(ps.left) || !has(ps.right)) {
    return key_error(where, "pair",
                     std::string(to_string(c.pair)) + " needs the " + to_string(ps.left) + " and " +
                         to_string(ps.right) + " sensors, which sensor_bytes does not both carry");
  }
  if (c.rms && !(*c.rms >= 0)) return key_error(where, "rms", "must be a non-negative number");
  return ok_status();
}

Result<CameraDescription> read_camera_description(const std::filesystem::path& path) {
  const std::string where = path.string();
  if (!std::filesystem::exists(path)) return Error{where + ": no such file"};
  cv::FileStorage fs;
  try {
    if (!fs.open(path.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_AUTO)) {
      return Error{where + ": cannot open as OpenCV FileStorage"};
    }
  } catch (const cv::Exception& e) {
    return Error{where + ": not a valid OpenCV FileStorage file (" + e.err + ")"};
  }
  CameraDescription c;
  try {
    const cv::FileNode size = fs["image_size"];
    if (size.empty() || size.isNone()) return key_error(where, "image_size", "missing");
    if (!size.isSeq() || size.size() != 2) return key_error(where, "image_size", "expected [width, height]");
    c.image_size = cv::Size(static_cast<int>(size[0]), static_cast<int>(size[1]));
    cv::Mat m;
    for (const auto& [name, k] : {std::pair{"K1", &c.K1}, std::pair{"K2", &c.K2}, std::pair{"R", &c.R}}) {
      if (std::string e = read_matrix(fs[name], 3, 3, m); !e.empty()) return key_error(where, name, e);
      *k = cv::Matx33d(m);
    }
    for (const auto& [name, d] : {std::pair{"D1", &c.D1}, std::pair{"D2", &c.D2}}) {
      cv::FileNode node = fs[name];
      if (node.empty() || node.isNone()) return key_error(where, name, "missing");
      node >> m;
      if (m.empty()) return key_error(where, name, "expected an opencv-matrix");
      m.convertTo(*d, CV_64F);
      *d = d->reshape(1, 1);
    }
    if (std::string e = read_matrix(fs["T"], 3, 1, m); !e.empty()) {
      if (std::string e2 = read_matrix(fs["T"], 1, 3, m); !e2.empty()) return key_error(where, "T", e);
      m = m.t();
    }
    c.T = cv::Vec3d(m.at<double>(0), m.at<double>(1), m.at<double>(2));
    if (cv::FileNode rms = fs["rms"]; !rms.empty() && !rms.isNone()) {
      if (!rms.isReal() && !rms.isInt()) return key_error(where, "rms", "expected a number");
      c.rms = static_cast<double>(rms);
    }
    std::string text;
    if (std::string e = read_string(fs["pair"], text); !e.empty()) return key_error(where, "pair", e);
    if (!text.empty()) {
      auto p = parse_stereo_pair(text);
      if (!p) return key_error(where, "pair", "\"" + text + "\" is not wide or narrow");
      c.pair = *p;
    }
    text.clear();
    if (std::string e = read_string(fs["bayer"], text); !e.empty()) return key_error(where, "bayer", e);
    if (!text.empty()) {
      auto b = parse_bayer_tile(text);
      if (!b) return key_error(where, "bayer", "\"" + text + "\" is not one of GBRG GRBG RGGB BGGR");
      c.bayer = *b;
    }
    if (cv::FileNode sb = fs["sensor_bytes"]; !sb.empty() && !sb.isNone()) {
      if (!sb.isSeq()) return key_error(where, "sensor_bytes", "expected a list of sensor names");
      c.sensor_bytes.clear();
      for (cv::FileNodeIterator it = sb.begin(); it != sb.end(); ++it) {
        if (!(*it).isString()) return key_error(where, "sensor_bytes", "entries must be strings");
        const std::string name = static_cast<std::string>(*it);
        auto s = parse_sensor(name);
        if (!s) return key_error(where, "sensor_bytes", "\"" + name + "\" is not right, middle or left");
        c.sensor_bytes.push_back(*s);
      }
    }
    if (std::string e = read_isometry(fs["T_head_camera"], c.T_head_camera); !e.empty()) {
      return key_error(where, "T_head_camera", e);
    }
    if (std::string e = read_isometry(fs["T_base_head"], c.T_base_head); !e.empty()) {
      return key_error(where, "T_base_head", e);
    }
  } catch (const cv::Exception& e) {
    return Error{where + ": " + e.err};
  }
  if (Status s = validate_camera_description(c, where); !s.ok()) return s.error();
  return c;
}

Status write_camera_description(const std::filesystem::path& path, const CameraDescription& c) {
  if (Status s = validate_camera_description(c, path.string()); !s.ok()) return s;
  const std::filesystem::path tmp = path.string() + ".tmp";
  try {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return Error{tmp.string() + ": cannot write"};
    fs << "image_size" << c.image_size;
    fs << "K1" << cv::Mat(c.K1) << "D1" << c.D1 << "K2" << cv::Mat(c.K2) << "D2" << c.D2;
    fs << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
    if (c.rms) fs << "rms" << *c.rms;
    fs << "pair" << to_string(c.pair) << "bayer" << to_string(c.bayer);
    fs << "sensor_bytes"
       << "[";
    for (Sensor s : c.sensor_bytes) fs << to_string(s);
    fs << "]";
    if (c.T_head_camera) fs << "T_head_camera" << to_mat(*c.T_head_camera);
    if (c.T_base_head) fs << "T_base_head" << to_mat(*c.T_base_head);
    fs.release();
  } catch (const cv::Exception& e) {
    return Error{tmp.string() + ": " + e.err};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{path.string() + ": cannot replace: " + ec.message()};
  return ok_status();
}

Result<SensorMap> sensor_map_for(const CameraDescription& c, ColourCoding coding) {
  const size_t need = static_cast<size_t>(sensors_in(coding));
  if (c.sensor_bytes.size() != need) {
    return Error{std::string("sensor_bytes has ") + std::to_string(c.sensor_bytes.size()) + " entries but " +
                 to_string(coding) + " frames carry " + std::to_string(need) + " sensors"};
  }
  SensorMap map = default_sensor_map(coding);
  for (size_t i = 0; i < need; ++i) map.byte_to_sensor[i] = c.sensor_bytes[i];
  return map;
}

Eigen::Isometry3d base_from_camera(const CameraDescription& c, double pan, double tilt) {
  const Eigen::Isometry3d head_pose = Eigen::Isometry3d(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()) *
                                                        Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()));
  return c.T_base_head.value_or(Eigen::Isometry3d::Identity()) * head_pose *
         c.T_head_camera.value_or(Eigen::Isometry3d::Identity());
}

}  // namespace lineloc

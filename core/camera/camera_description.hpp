// The camera description of DESIGN.md §5 (`camera.yaml`, OpenCV FileStorage YAML): the stereo calibration of
// the chosen XB3 pair as cv::stereoCalibrate returns it (camera 1 = the left sensor of the pair), how the
// raw frame's bytes map to sensors, the Bayer tile, and where the camera sits on the pan-tilt head and the
// head on the robot. `lineloc calibrate` writes the calibration part; the rest is completed by hand.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string_view>

#include "core/camera/raw_frame_layout.hpp"
#include "core/common/result.hpp"

namespace lineloc {

// Wide = left + right sensors (0.24 m), narrow = middle + right (0.12 m).
enum class StereoPair { kWide, kNarrow };
// The colours of the 2x2 Bayer tile, first row then second row.
enum class BayerTile { kGBRG, kGRBG, kRGGB, kBGGR };

const char* to_string(StereoPair pair);
const char* to_string(BayerTile tile);
std::optional<StereoPair> parse_stereo_pair(std::string_view text);  // "wide", "narrow"
std::optional<BayerTile> parse_bayer_tile(std::string_view text);    // "GBRG", ...

// The OpenCV conversion code that debayers a mosaic with this tile into BGR. OpenCV names its codes after
// the tile's second row, so GBRG is COLOR_BayerGR2BGR (checked on synthetic mosaics in the unit tests).
int opencv_bayer_to_bgr(BayerTile tile);

// Camera 1 (left) and camera 2 (right) of a pair.
struct PairSensors {
  Sensor left;
  Sensor right;
};
PairSensors sensors_of(StereoPair pair);

struct CameraDescription {
  cv::Size image_size;        // the resolution the calibration is for
  cv::Matx33d K1, K2;         // intrinsics of camera 1 and 2
  cv::Mat D1, D2;             // distortion, 1xN double (N = 4, 5, 8, 12 or 14)
  cv::Matx33d R;              // rotation camera 1 -> camera 2: X2 = R X1 + T
  cv::Vec3d T;                // metres
  std::optional<double> rms;  // reprojection error of the calibration, pixels
  StereoPair pair = StereoPair::kWide;
  BayerTile bayer = BayerTile::kGBRG;
  // sensor_bytes: byte i of an RGB8 pixel belongs to sensor_bytes[i] (3 entries; 2 for the 16-bit codings).
  std::vector<Sensor> sensor_bytes{Sensor::kRight, Sensor::kMiddle, Sensor::kLeft};
  // Camera-1 optical frame (z forward, x right, y down) in the head frame, and the head frame at pan = tilt
  // = 0 (x forward, y left, z up, origin on the pan axis) in the robot base frame. Absent in a file that
  // only holds a calibration; building scans needs both.
  std::optional<Eigen::Isometry3d> T_head_camera;
  std::optional<Eigen::Isometry3d> T_base_head;

  double baseline() const { return cv::norm(T); }
};

// Reads and validates camera.yaml. Every error names the file, the key and the reason (a missing key, a
// matrix of the wrong shape, a non-rotation R, a sensor named twice, a non-rigid extrinsic, ...).
Result<CameraDescription> read_camera_description(const std::filesystem::path& path);

// Checks a description in memory the way the reader does; `where` prefixes the messages.
Status validate_camera_description(const CameraDescription& camera, const std::string& where);

// Writes every field that is set, atomically (a temporary file renamed over `path`).
Status write_camera_description(const std::filesystem::path& path, const CameraDescription& camera);

// The sensor map of a raw frame layout from sensor_bytes (RGB8 needs 3 entries, the 16-bit codings 2).
Result<SensorMap> sensor_map_for(const CameraDescription& camera, ColourCoding coding);

// Camera-1 optical frame in the robot base frame for a view at (pan, tilt), radians:
// T_base_head * Rz(pan) * Ry(-tilt) * T_head_camera (positive pan turns left, positive tilt looks up).
// Requires both extrinsics (validated by the reader).
Eigen::Isometry3d base_from_camera(const CameraDescription& camera, double pan, double tilt);

}  // namespace lineloc

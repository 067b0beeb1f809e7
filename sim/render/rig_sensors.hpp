// Where the three XB3 sensors sit relative to camera 1 of the described pair. Camera 2 follows the
// calibration (X2 = R X1 + T); the third sensor lies on the same baseline with camera 1's orientation and
// intrinsics: the middle sensor halfway between left and right of the wide pair, the left sensor as far
// left of the middle one as the right is to its right for the narrow pair.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>

#include "core/camera/camera_description.hpp"

namespace lineloc::sim {

struct RigSensor {
  Sensor sensor = Sensor::kLeft;
  bool camera1_intrinsics = true;  // K1, D1; otherwise K2, D2 (camera 2)
  Eigen::Isometry3d camera1_from_sensor = Eigen::Isometry3d::Identity();
};

// In order: camera 1, camera 2, the third sensor.
std::array<RigSensor, 3> rig_sensors(const CameraDescription& camera);

}  // namespace lineloc::sim

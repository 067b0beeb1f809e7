#include "sim/render/rig_sensors.hpp"

#include <opencv2/core/eigen.hpp>

namespace lineloc::sim {

std::array<RigSensor, 3> rig_sensors(const CameraDescription& camera) {
  Eigen::Matrix3d R;
  cv::cv2eigen(cv::Mat(camera.R), R);
  const Eigen::Vector3d T(camera.T[0], camera.T[1], camera.T[2]);
  // X1 = R^T (X2 - T): camera 2's pose in camera 1's frame.
  Eigen::Isometry3d camera1_from_camera2 = Eigen::Isometry3d::Identity();
  camera1_from_camera2.linear() = R.transpose();
  camera1_from_camera2.translation() = -R.transpose() * T;
  const Eigen::Vector3d c2 = camera1_from_camera2.translation();

  const PairSensors pair = sensors_of(camera.pair);
  std::array<RigSensor, 3> rig;
  rig[0] = {pair.left, true, Eigen::Isometry3d::Identity()};
  rig[1] = {pair.right, false, camera1_from_camera2};
  Eigen::Isometry3d third = Eigen::Isometry3d::Identity();
  if (camera.pair == StereoPair::kWide) {
    third.translation() = 0.5 * c2;
    rig[2] = {Sensor::kMiddle, true, third};
  } else {
    third.translation() = -c2;
    rig[2] = {Sensor::kLeft, true, third};
  }
  return rig;
}

}  // namespace lineloc::sim

// Picks the camera implementation from one configuration string (ros2_control style: mock and real swap by
// one line): "dc1394" or "dc1394:GUID" (hex), "sim", "replay:DIR". Lives with the simulated devices because
// it must know all three.
#pragma once

#include <memory>
#include <string_view>

#include "core/common/result.hpp"
#include "drivers/sim/sim_camera_source.hpp"
#include "drivers/xb3/camera_source.hpp"

namespace lineloc::drivers {

struct CameraSourceOptions {
  SimCameraOptions sim;       // for "sim"
  bool replay_paced = false;  // for "replay:DIR": keep the recorded intervals
};

Result<std::unique_ptr<CameraSource>> make_camera_source(std::string_view spec,
                                                         const CameraSourceOptions& options = {});

}  // namespace lineloc::drivers

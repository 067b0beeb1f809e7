// The `odometry:` section of the daemon's YAML (DESIGN.md §5), also read by `lineloc odom`: the interface,
// the wheel-tick frame layout and the geometry that turns ticks into metres. One function builds and
// validates it; errors name the file, the key path and the reason.
#pragma once

#include <string>

#include "core/common/result.hpp"
#include "drivers/can_odometry/can_frame_layout.hpp"

namespace YAML {
class Node;
}

namespace lineloc::drivers {

struct CanOdometryConfig {
  std::string interface = "can0";  // SocketCAN name, or unix:/path (SOCK_SEQPACKET of struct can_frame)
  CanFrameLayout layout;
  double ticks_per_metre_left = 40000.0;
  double ticks_per_metre_right = 40000.0;
  double track_width = 0.56;  // metres between the wheel contact points
  double timeout = 0.5;       // seconds without a frame -> degraded
};

Status check_config(const CanOdometryConfig& config);

// `root` is the whole document (it must hold `odometry:`); `source` names it in messages ("odom.yaml").
// Unknown keys are errors (a misspelt key would otherwise silently take its default).
Result<CanOdometryConfig> parse_odometry_config(const YAML::Node& root, const std::string& source);
Result<CanOdometryConfig> parse_odometry_config_text(const std::string& yaml, const std::string& source);
Result<CanOdometryConfig> load_odometry_config(const std::string& path);

}  // namespace lineloc::drivers

#include "drivers/sim/camera_sources.hpp"

#include <charconv>
#include <string>

#include "drivers/xb3/dc1394_camera_source.hpp"
#include "drivers/xb3/replay_camera_source.hpp"

namespace lineloc::drivers {

Result<std::unique_ptr<CameraSource>> make_camera_source(std::string_view spec,
                                                         const CameraSourceOptions& options) {
  if (spec == "sim") return std::unique_ptr<CameraSource>(std::make_unique<SimCameraSource>(options.sim));
  if (spec.starts_with("replay:") && spec.size() > 7) {
    return std::unique_ptr<CameraSource>(
        std::make_unique<ReplayCameraSource>(std::string(spec.substr(7)), options.replay_paced));
  }
  if (spec == "dc1394") return std::unique_ptr<CameraSource>(std::make_unique<Dc1394CameraSource>());
  if (spec.starts_with("dc1394:")) {
    std::string_view hex = spec.substr(7);
    if (hex.starts_with("0x")) hex.remove_prefix(2);
    uint64_t guid = 0;
    const auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), guid, 16);
    if (hex.empty() || ec != std::errc() || end != hex.data() + hex.size()) {
      return Error{"camera source '" + std::string(spec) +
                   "': GUID must be hexadecimal, e.g. dc1394:00b09d0100a1b2c3"};
    }
    return std::unique_ptr<CameraSource>(std::make_unique<Dc1394CameraSource>(guid));
  }
  return Error{"camera source '" + std::string(spec) + "': expected sim, replay:DIR, dc1394 or dc1394:GUID"};
}

}  // namespace lineloc::drivers

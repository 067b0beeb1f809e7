// The libdc1394 steps for the Bumblebee XB3 (DESIGN.md §3): find it, put it in Format7 mode 3 on a 1394b bus
// at S800, read its Point Grey registers, start the capture. Each step returns a Status naming what failed.
// Thread context: the camera thread (libdc1394 handles are not shared).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/raw_frame_layout.hpp"
#include "core/common/result.hpp"
#include "drivers/xb3/dc1394_handles.hpp"

namespace lineloc::drivers {

inline constexpr char kXb3ModelPrefix[] = "Bumblebee XB3";
inline constexpr uint64_t kXb3BayerTileRegister = 0x1040;   // ASCII, e.g. "GBRG"
inline constexpr uint64_t kXb3SensorInfoRegister = 0x1F28;  // sensor and model information
inline constexpr uint64_t kXb3SerialRegister = 0x1F20;      // camera serial number
inline constexpr int kXb3DmaBuffers = 4;

struct IidcCameraInfo {
  uint64_t guid = 0;
  int unit = 0;
  std::string vendor;
  std::string model;
};

// Every IIDC camera libdc1394 sees (FireWire, and USB through libusb). An empty list when there are none;
// an Error only when libdc1394 cannot start at all.
Result<std::vector<IidcCameraInfo>> enumerate_iidc_cameras(dc1394_t* context);

// The camera with `guid`, else (no guid) the first whose model starts with "Bumblebee XB3".
Result<Dc1394Camera> find_xb3(dc1394_t* context, std::optional<uint64_t> guid);

// 1394B operation mode first (bandwidth allocation at S800 fails otherwise), then S800, Format7 mode 3, the
// ROI at 0,0 and the coding, with the camera's recommended packet size.
Status configure_format7(dc1394camera_t* camera, const RawFrameLayout& layout);

struct Xb3Registers {
  std::string bayer_tile;  // "GBRG" on the colour XB3
  uint32_t serial = 0;
  uint32_t sensor_info = 0;
};
Result<Xb3Registers> read_xb3_registers(dc1394camera_t* camera);

// Sets up 4 DMA buffers and switches transmission on, retrying the switch a few times (the XB3 sometimes
// refuses the first). The Dc1394Capture undoes both.
Result<std::unique_ptr<Dc1394Capture>> start_capture(dc1394camera_t* camera);

// The Bayer tile register's 32 bits as the four ASCII letters they hold, most significant byte first.
std::string bayer_tile_from_register(uint32_t value);

}  // namespace lineloc::drivers

#include "drivers/xb3/dc1394_xb3.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <thread>

namespace lineloc::drivers {
namespace {

Error dc1394_error(const char* step, dc1394error_t err) {
  return Error{std::string("libdc1394: ") + step + ": " + dc1394_error_get_string(err)};
}

std::string guid_text(uint64_t guid) {
  char text[24];
  std::snprintf(text, sizeof text, "%016" PRIx64, guid);
  return text;
}

dc1394color_coding_t dc1394_coding(ColourCoding coding) {
  switch (coding) {
    case ColourCoding::kRgb8:
      return DC1394_COLOR_CODING_RGB8;
    case ColourCoding::kRaw16:
      return DC1394_COLOR_CODING_RAW16;
    case ColourCoding::kMono16:
      return DC1394_COLOR_CODING_MONO16;
  }
  return DC1394_COLOR_CODING_RGB8;
}

Result<Dc1394CameraList> camera_list(dc1394_t* context) {
  dc1394camera_list_t* raw = nullptr;
  if (const dc1394error_t err = dc1394_camera_enumerate(context, &raw); err != DC1394_SUCCESS) {
    return dc1394_error("enumerate cameras", err);
  }
  return Dc1394CameraList(raw);
}

}  // namespace

Result<std::vector<IidcCameraInfo>> enumerate_iidc_cameras(dc1394_t* context) {
  auto list = camera_list(context);
  if (!list) return list.error();
  std::vector<IidcCameraInfo> cameras;
  for (uint32_t i = 0; i < (*list)->num; ++i) {
    const dc1394camera_id_t id = (*list)->ids[i];
    Dc1394Camera camera(dc1394_camera_new_unit(context, id.guid, id.unit));
    IidcCameraInfo info{id.guid, id.unit, "", ""};
    if (camera) {
      info.vendor = camera->vendor ? camera->vendor : "";
      info.model = camera->model ? camera->model : "";
    }
    cameras.push_back(std::move(info));
  }
  return cameras;
}

Result<Dc1394Camera> find_xb3(dc1394_t* context, std::optional<uint64_t> guid) {
  auto list = camera_list(context);
  if (!list) return list.error();
  for (uint32_t i = 0; i < (*list)->num; ++i) {
    const dc1394camera_id_t id = (*list)->ids[i];
    if (guid && id.guid != *guid) continue;
    Dc1394Camera camera(dc1394_camera_new_unit(context, id.guid, id.unit));
    if (!camera) continue;
    if (guid ||
        (camera->model && std::strncmp(camera->model, kXb3ModelPrefix, std::strlen(kXb3ModelPrefix)) == 0)) {
      return camera;
    }
  }
  if (guid) return Error{"libdc1394: no camera with GUID " + guid_text(*guid) + " on the bus"};
  return Error{"libdc1394: no camera whose model starts with \"" + std::string(kXb3ModelPrefix) + "\" (" +
               std::to_string((*list)->num) + " IIDC cameras found)"};
}

Status configure_format7(dc1394camera_t* camera, const RawFrameLayout& layout) {
  if (auto e = dc1394_video_set_operation_mode(camera, DC1394_OPERATION_MODE_1394B); e != DC1394_SUCCESS) {
    return dc1394_error("set operation mode 1394B", e);
  }
  if (auto e = dc1394_video_set_iso_speed(camera, DC1394_ISO_SPEED_800); e != DC1394_SUCCESS) {
    return dc1394_error("set ISO speed 800", e);
  }
  if (auto e = dc1394_video_set_mode(camera, DC1394_VIDEO_MODE_FORMAT7_3); e != DC1394_SUCCESS) {
    return dc1394_error("set video mode Format7 mode 3", e);
  }
  if (auto e = dc1394_format7_set_roi(camera, DC1394_VIDEO_MODE_FORMAT7_3, dc1394_coding(layout.coding),
                                      DC1394_USE_RECOMMENDED, 0, 0, layout.width, layout.height);
      e != DC1394_SUCCESS) {
    return dc1394_error("set Format7 ROI, coding and packet size", e);
  }
  return ok_status();
}

std::string bayer_tile_from_register(uint32_t value) {
  std::string tile(4, '?');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((value >> (24 - 8 * i)) & 0xFF);
    tile[i] = (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  return tile;
}

Result<Xb3Registers> read_xb3_registers(dc1394camera_t* camera) {
  uint32_t tile = 0, serial = 0, sensor = 0;
  if (auto e = dc1394_get_control_register(camera, kXb3BayerTileRegister, &tile); e != DC1394_SUCCESS) {
    return dc1394_error("read Bayer tile register 0x1040", e);
  }
  if (auto e = dc1394_get_control_register(camera, kXb3SerialRegister, &serial); e != DC1394_SUCCESS) {
    return dc1394_error("read serial number register 0x1F20", e);
  }
  if (auto e = dc1394_get_control_register(camera, kXb3SensorInfoRegister, &sensor); e != DC1394_SUCCESS) {
    return dc1394_error("read sensor info register 0x1F28", e);
  }
  return Xb3Registers{bayer_tile_from_register(tile), serial, sensor};
}

Result<std::unique_ptr<Dc1394Capture>> start_capture(dc1394camera_t* camera) {
  if (auto e = dc1394_capture_setup(camera, kXb3DmaBuffers, DC1394_CAPTURE_FLAGS_DEFAULT);
      e != DC1394_SUCCESS) {
    return dc1394_error("capture setup with 4 DMA buffers", e);
  }
  auto capture = std::make_unique<Dc1394Capture>(camera);  // from here on, every return stops the capture
  dc1394error_t err = DC1394_SUCCESS;
  for (int attempt = 0; attempt < 5; ++attempt) {
    err = dc1394_video_set_transmission(camera, DC1394_ON);
    dc1394switch_t on = DC1394_OFF;
    if (err == DC1394_SUCCESS && dc1394_video_get_transmission(camera, &on) == DC1394_SUCCESS &&
        on == DC1394_ON) {
      return capture;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return err != DC1394_SUCCESS ? dc1394_error("start transmission", err)
                               : Error{"libdc1394: transmission did not switch on after 5 attempts"};
}

}  // namespace lineloc::drivers

#include "drivers/xb3/frame_recorder.hpp"

#include <cstdio>

#include "core/camera/raw_frame_file.hpp"

namespace lineloc::drivers {

Status FrameRecorder::record(const RawFrame& frame, int scan, int view, double pan_deg, double tilt_deg) {
  std::error_code ec;
  std::filesystem::create_directories(dir_ / "frames", ec);
  if (ec) return Error{(dir_ / "frames").string() + ": " + ec.message()};
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.%s", entries_.size(),
                frame.layout.coding == ColourCoding::kRgb8 ? "ppm" : "pgm");
  const std::filesystem::path path = dir_ / "frames" / name;
  if (Status s = write_raw_frame_file(path, frame.layout.coding, frame.layout.width, frame.layout.height,
                                      frame.bytes);
      !s) {
    return s;
  }
  entries_.push_back(
      {static_cast<double>(frame.timestamp_ns) * 1e-9 + time_offset_s_, scan, view, pan_deg, tilt_deg, path});
  return ok_status();
}

Status FrameRecorder::finish() { return write_frame_index(dir_, entries_); }

}  // namespace lineloc::drivers

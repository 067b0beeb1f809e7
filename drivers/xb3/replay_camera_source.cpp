#include "drivers/xb3/replay_camera_source.hpp"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <array>

#include "core/camera/raw_frame_file.hpp"

namespace lineloc::drivers {
namespace {

// The 16-bit codings share one file type (P5), so a file matches either.
bool same_shape(const RawFrameFileHeader& h, const RawFrameLayout& layout) {
  const bool sixteen = layout.coding != ColourCoding::kRgb8;
  return h.width == layout.width && h.height == layout.height && (h.coding != ColourCoding::kRgb8) == sixteen;
}

// Reads exactly `n` bytes at `offset` (pread retries short reads); false on error or end of file.
bool read_at(int fd, uint8_t* dst, std::size_t n, off_t offset) {
  while (n > 0) {
    const ssize_t got = pread(fd, dst, n, offset);
    if (got <= 0) return false;
    dst += got;
    n -= static_cast<std::size_t>(got);
    offset += got;
  }
  return true;
}

}  // namespace

Status ReplayCameraSource::do_configure(const CameraConfig& config) {
  auto frames = read_frame_index(dir_);
  if (!frames) return Error{"replay: " + frames.error().message};
  for (const FrameEntry& f : *frames) {
    auto file = read_raw_frame_file(f.image);  // checked once here so playback cannot meet a bad file
    if (!file) return Error{"replay: " + file.error().message};
    if (!same_shape(file->header, config.layout)) {
      return Error{"replay: " + f.image.string() + " is " + std::to_string(file->header.width) + "x" +
                   std::to_string(file->header.height) + " " + to_string(file->header.coding) +
                   ", configured " + std::to_string(config.layout.width) + "x" +
                   std::to_string(config.layout.height) + " " + to_string(config.layout.coding)};
    }
  }
  frames_ = std::move(*frames);
  layout_ = config.layout;
  return ok_status();
}

Status ReplayCameraSource::do_start() {
  next_ = 0;
  start_ns_ = monotonic_ns();
  return ok_status();
}

FrameStatus ReplayCameraSource::do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer,
                                              DeviceFrame& frame) {
  if (next_ >= frames_.size()) return FrameStatus::kEnded;
  const FrameEntry& entry = frames_[next_];
  if (paced_) {
    const int64_t due = start_ns_ + static_cast<int64_t>((entry.t - frames_.front().t) * 1e9);
    const int64_t wake = due < deadline_ns ? due : deadline_ns;
    const timespec ts{static_cast<time_t>(wake / 1'000'000'000), static_cast<long>(wake % 1'000'000'000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
    if (due > deadline_ns) return FrameStatus::kTimeout;
  }
  const int fd = open(entry.image.c_str(), O_RDONLY | O_CLOEXEC);
  std::array<uint8_t, kMaxRawFrameHeaderBytes> head{};
  const ssize_t head_bytes = fd < 0 ? -1 : pread(fd, head.data(), head.size(), 0);
  auto header =
      parse_raw_frame_header({head.data(), head_bytes > 0 ? static_cast<std::size_t>(head_bytes) : 0});
  const bool ok = header.ok() && same_shape(*header, layout_) &&
                  read_at(fd, buffer.data(), buffer.size(), static_cast<off_t>(header->header_bytes));
  if (fd >= 0) close(fd);
  ++next_;
  if (!ok) {
    set_error("replay: " + entry.image.string() + " could not be read as configured");
    return FrameStatus::kDeviceError;
  }
  frame.timestamp_ns = static_cast<int64_t>(entry.t * 1e9);
  frame.corrupt = false;
  return FrameStatus::kOk;
}

}  // namespace lineloc::drivers

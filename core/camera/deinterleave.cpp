#include "core/camera/deinterleave.hpp"

namespace lineloc {

std::span<const uint8_t> BayerPlanes::of(Sensor s) const {
  for (int i = 0; i < count; ++i) {
    if (sensor[i] == s) return {plane[i].data(), static_cast<std::size_t>(width) * height};
  }
  return {};
}

namespace {

// One pass over the frame per plane keeps each inner loop a simple strided gather the compiler vectorizes.
template <int kStride>
void gather(const uint8_t* raw, std::size_t pixels, std::array<uint8_t*, 3> dst) {
  for (int b = 0; b < kStride; ++b) {
    const uint8_t* src = raw + b;
    uint8_t* d = dst[b];
    for (std::size_t p = 0; p < pixels; ++p) d[p] = src[p * kStride];
  }
}

}  // namespace

Status deinterleave_frame(std::span<const uint8_t> raw, const RawFrameLayout& layout, BayerPlanes& out) {
  if (Status s = validate_layout(layout); !s) return s;
  if (Status s = validate_frame_size(layout, raw.size()); !s) return s;
  const int n = sensors_in(layout.coding);
  const std::size_t pixels = static_cast<std::size_t>(layout.width) * layout.height;
  std::array<uint8_t*, 3> dst{};
  for (int i = 0; i < n; ++i) {
    if (out.plane[i].size() < pixels) out.plane[i].resize(pixels);
    dst[i] = out.plane[i].data();
    out.sensor[i] = layout.sensors.byte_to_sensor[i];
  }
  out.width = layout.width;
  out.height = layout.height;
  out.count = n;
  if (n == 3) {
    gather<3>(raw.data(), pixels, dst);
  } else {
    gather<2>(raw.data(), pixels, dst);
  }
  return ok_status();
}

}  // namespace lineloc

#include "core/camera/raw_frame_layout.hpp"

#include <string>

namespace lineloc {

const char* to_string(ColourCoding coding) {
  switch (coding) {
    case ColourCoding::kRgb8:
      return "RGB8";
    case ColourCoding::kRaw16:
      return "RAW16";
    case ColourCoding::kMono16:
      return "MONO16";
  }
  return "unknown";
}

const char* to_string(Sensor sensor) {
  switch (sensor) {
    case Sensor::kRight:
      return "right";
    case Sensor::kMiddle:
      return "middle";
    case Sensor::kLeft:
      return "left";
  }
  return "unknown";
}

std::optional<ColourCoding> parse_colour_coding(std::string_view text) {
  for (ColourCoding c : {ColourCoding::kRgb8, ColourCoding::kRaw16, ColourCoding::kMono16}) {
    if (text == to_string(c)) return c;
  }
  return std::nullopt;
}

std::optional<Sensor> parse_sensor(std::string_view text) {
  for (Sensor s : {Sensor::kRight, Sensor::kMiddle, Sensor::kLeft}) {
    if (text == to_string(s)) return s;
  }
  return std::nullopt;
}

int sensors_in(ColourCoding coding) { return coding == ColourCoding::kRgb8 ? 3 : 2; }

SensorMap default_sensor_map(ColourCoding coding) {
  if (coding == ColourCoding::kRgb8) return SensorMap{{Sensor::kRight, Sensor::kMiddle, Sensor::kLeft}};
  // The third entry is unused in the 16-bit codings.
  return SensorMap{{Sensor::kRight, Sensor::kLeft, Sensor::kMiddle}};
}

std::size_t expected_frame_bytes(const RawFrameLayout& layout) {
  if (layout.width <= 0 || layout.height <= 0) return 0;
  return static_cast<std::size_t>(layout.width) * static_cast<std::size_t>(layout.height) *
         static_cast<std::size_t>(sensors_in(layout.coding));
}

Status validate_layout(const RawFrameLayout& layout) {
  if (layout.width <= 0 || layout.height <= 0 || layout.width % 2 != 0 || layout.height % 2 != 0) {
    return Error{"raw frame " + std::to_string(layout.width) + "x" + std::to_string(layout.height) +
                 ": width and height must be positive and even (a Bayer tile is 2x2)"};
  }
  const int n = sensors_in(layout.coding);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (layout.sensors.byte_to_sensor[i] == layout.sensors.byte_to_sensor[j]) {
        return Error{std::string("sensor map: bytes ") + std::to_string(i) + " and " + std::to_string(j) +
                     " both name the " + to_string(layout.sensors.byte_to_sensor[i]) + " sensor"};
      }
    }
  }
  return ok_status();
}

Status validate_frame_size(const RawFrameLayout& layout, std::size_t bytes) {
  const std::size_t expected = expected_frame_bytes(layout);
  if (bytes >= expected && expected > 0) return ok_status();
  return Error{std::string("raw ") + to_string(layout.coding) + " frame " + std::to_string(layout.width) +
               "x" + std::to_string(layout.height) + " needs " + std::to_string(expected) + " bytes (" +
               std::to_string(sensors_in(layout.coding)) + " per pixel), buffer has " +
               std::to_string(bytes)};
}

}  // namespace lineloc

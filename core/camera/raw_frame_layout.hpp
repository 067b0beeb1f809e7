// The byte layout of a raw Bumblebee XB3 Format7 mode 3 frame (DESIGN.md §3): in RGB8 every pixel carries
// three bytes, one per sensor; in RAW16/MONO16 two bytes, one per sensor of a pair. Each sensor's bytes form
// an 8-bit Bayer mosaic. Which byte belongs to which sensor is configuration (`sensor_bytes` in camera.yaml)
// because open drivers disagree on left and right.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc {

enum class ColourCoding { kRgb8, kRaw16, kMono16 };
enum class Sensor { kRight, kMiddle, kLeft };

const char* to_string(ColourCoding coding);
const char* to_string(Sensor sensor);
std::optional<ColourCoding> parse_colour_coding(std::string_view text);  // "RGB8", "RAW16", "MONO16"
std::optional<Sensor> parse_sensor(std::string_view text);               // "right", "middle", "left"

// Bytes per pixel, which is also the number of sensors a frame carries: 3 for RGB8, 2 for the 16-bit codings.
int sensors_in(ColourCoding coding);

// byte_to_sensor[i] is the sensor whose Bayer value is byte i of every pixel; only the first
// sensors_in(coding) entries are used.
struct SensorMap {
  std::array<Sensor, 3> byte_to_sensor{Sensor::kRight, Sensor::kMiddle, Sensor::kLeft};
};

// The vendor's map: RGB8 red=right, green=middle, blue=left; the 16-bit codings carry the wide pair,
// right then left.
SensorMap default_sensor_map(ColourCoding coding);

struct RawFrameLayout {
  ColourCoding coding = ColourCoding::kRgb8;
  int width = 1280;
  int height = 960;
  SensorMap sensors = default_sensor_map(ColourCoding::kRgb8);
};

// Size of the image data of a frame with this layout (no padding).
std::size_t expected_frame_bytes(const RawFrameLayout& layout);

// Checks the layout itself: positive, even width and height (a Bayer tile is 2x2) and no sensor named twice.
Status validate_layout(const RawFrameLayout& layout);

// Checks that a buffer of `bytes` holds a frame of this layout: at least expected_frame_bytes (a camera may
// append packet padding), and says what was expected otherwise.
Status validate_frame_size(const RawFrameLayout& layout, std::size_t bytes);

}  // namespace lineloc

// PLY 1.0 reader for omnidirectional scans (DESIGN.md §5). It reads what common tools write (Open3D, PCL,
// CloudCompare, meshlab): ascii or binary_little_endian, any number of elements and properties of any PLY
// scalar type or list, comments and obj_info lines. Only element `vertex` and its x, y, z and optional
// `building` are kept; everything else is parsed just far enough to skip it, so that a wrong count or a
// truncated body is still noticed instead of silently yielding fewer points.
#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "core/session/session.hpp"

namespace lineloc {
namespace {

enum class PlyType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // the item type for lists
  std::optional<PlyType> list_count_type;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool binary = false;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after "end_header\n"
  int body_first_line = 0;      // line number of the first body line (ascii)
};

// Where x, y, z and building sit among the vertex properties.
struct VertexLayout {
  int x = -1, y = -1, z = -1, building = -1;
};

std::optional<PlyType> parse_type(std::string_view s) {
  static constexpr std::array<std::pair<std::string_view, PlyType>, 16> kTypes{{
      {"char", PlyType::kInt8},
      {"int8", PlyType::kInt8},
      {"uchar", PlyType::kUInt8},
      {"uint8", PlyType::kUInt8},
      {"short", PlyType::kInt16},
      {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUInt16},
      {"uint16", PlyType::kUInt16},
      {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},
      {"uint", PlyType::kUInt32},
      {"uint32", PlyType::kUInt32},
      {"float", PlyType::kFloat32},
      {"float32", PlyType::kFloat32},
      {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64},
  }};
  for (const auto& [name, type] : kTypes) {
    if (name == s) return type;
  }
  return std::nullopt;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUInt8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Next line of `text` starting at `pos` (without '\n' or a trailing '\r'); advances `pos`.
std::optional<std::string_view> next_line(std::string_view text, std::size_t& pos) {
  if (pos >= text.size()) return std::nullopt;
  const std::size_t nl = text.find('\n', pos);
  const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
  std::string_view line = text.substr(pos, end - pos);
  pos = nl == std::string_view::npos ? text.size() : nl + 1;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

Result<PlyHeader> parse_header(const std::string& file, std::string_view text) {
  auto at = [&](int line) { return file + ":" + std::to_string(line) + ": "; };
  PlyHeader header;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_format = false;
  while (true) {
    const auto line = next_line(text, pos);
    if (!line) return Error{file + ": no end_header line (truncated or not a PLY file)"};
    ++line_no;
    const auto words = split_words(*line);
    if (line_no == 1) {
      if (words.size() != 1 || words[0] != "ply")
        return Error{at(1) + "not a PLY file (first line is not 'ply')"};
      continue;
    }
    if (words.empty()) continue;
    const std::string_view key = words[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      if (!have_format) return Error{at(line_no) + "end_header before any format line"};
      header.body_offset = pos;
      header.body_first_line = line_no + 1;
      return header;
    }
    if (key == "format") {
      if (words.size() != 3) return Error{at(line_no) + "format line needs an encoding and a version"};
      if (words[2] != "1.0") return Error{at(line_no) + "unsupported PLY version " + std::string(words[2])};
      if (words[1] == "ascii") {
        header.binary = false;
      } else if (words[1] == "binary_little_endian") {
        header.binary = true;
      } else if (words[1] == "binary_big_endian") {
        return Error{at(line_no) +
                     "binary_big_endian PLY is not supported (write ascii or binary_little_endian)"};
      } else {
        return Error{at(line_no) + "unknown PLY format '" + std::string(words[1]) + "'"};
      }
      have_format = true;
    } else if (key == "element") {
      std::uint64_t count = 0;
      const bool count_ok = words.size() == 3 &&
                            std::from_chars(words[2].data(), words[2].data() + words[2].size(), count).ptr ==
                                words[2].data() + words[2].size();
      if (!count_ok) return Error{at(line_no) + "element line must be 'element NAME COUNT' with COUNT >= 0"};
      header.elements.push_back({std::string(words[1]), count, {}});
    } else if (key == "property") {
      if (header.elements.empty()) return Error{at(line_no) + "property before any element"};
      PlyProperty prop;
      if (words.size() == 5 && words[1] == "list") {
        const auto count_type = parse_type(words[2]);
        const auto item_type = parse_type(words[3]);
        if (!count_type || !item_type) return Error{at(line_no) + "unknown type in list property"};
        if (*count_type == PlyType::kFloat32 || *count_type == PlyType::kFloat64) {
          return Error{at(line_no) + "a list count must have an integer type"};
        }
        prop = {std::string(words[4]), *item_type, *count_type};
      } else if (words.size() == 3) {
        const auto type = parse_type(words[1]);
        if (!type) return Error{at(line_no) + "unknown property type '" + std::string(words[1]) + "'"};
        prop = {std::string(words[2]), *type, std::nullopt};
      } else {
        return Error{at(line_no) + "property line must be 'property TYPE NAME' or 'property list T T NAME'"};
      }
      for (const PlyProperty& other : header.elements.back().properties) {
        if (other.name == prop.name) return Error{at(line_no) + "duplicate property '" + prop.name + "'"};
      }
      header.elements.back().properties.push_back(std::move(prop));
    } else {
      return Error{at(line_no) + "unknown header keyword '" + std::string(key) + "'"};
    }
  }
}

Result<VertexLayout> vertex_layout(const std::string& file, const PlyElement& vertex) {
  VertexLayout layout;
  for (int i = 0; i < static_cast<int>(vertex.properties.size()); ++i) {
    const PlyProperty& p = vertex.properties[i];
    int* slot = p.name == "x"          ? &layout.x
                : p.name == "y"        ? &layout.y
                : p.name == "z"        ? &layout.z
                : p.name == "building" ? &layout.building
                                       : nullptr;
    if (!slot) continue;
    if (p.list_count_type)
      return Error{file + ": vertex property '" + p.name + "' must be a scalar, not a list"};
    *slot = i;
  }
  if (layout.x < 0 || layout.y < 0 || layout.z < 0) {
    return Error{file + ": element vertex lacks property x, y or z"};
  }
  return layout;
}

// Builds a point from the scalar values of one vertex; returns the reason when a value is unusable.
std::optional<std::string> make_point(const std::vector<double>& values, const VertexLayout& layout,
                                      ScanPoint& point) {
  const std::array<std::pair<int, float*>, 3> coords{
      {{layout.x, &point.x}, {layout.y, &point.y}, {layout.z, &point.z}}};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const double raw = values[coords[i].first];
    if (std::isnan(raw)) return std::string(names[i]) + " is NaN";
    const float v = static_cast<float>(raw);
    if (!std::isfinite(v))
      return std::string(names[i]) + " = " + std::to_string(raw) + " is not a finite float";
    *coords[i].second = v;
  }
  point.building = 1.0f;
  if (layout.building >= 0) {
    const double b = values[layout.building];
    if (std::isnan(b)) return "building is NaN";
    if (!(b >= 0.0 && b <= 1.0)) return "building = " + std::to_string(b) + " is outside [0, 1]";
    point.building = static_cast<float>(b);
  }
  return std::nullopt;
}

template <typename T>
T load_little_endian(const unsigned char* p) {
  std::array<unsigned char, sizeof(T)> bytes;
  std::memcpy(bytes.data(), p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
  return std::bit_cast<T>(bytes);
}

double load_scalar(PlyType type, const unsigned char* p) {
  switch (type) {
    case PlyType::kInt8:
      return load_little_endian<std::int8_t>(p);
    case PlyType::kUInt8:
      return load_little_endian<std::uint8_t>(p);
    case PlyType::kInt16:
      return load_little_endian<std::int16_t>(p);
    case PlyType::kUInt16:
      return load_little_endian<std::uint16_t>(p);
    case PlyType::kInt32:
      return load_little_endian<std::int32_t>(p);
    case PlyType::kUInt32:
      return load_little_endian<std::uint32_t>(p);
    case PlyType::kFloat32:
      return load_little_endian<float>(p);
    case PlyType::kFloat64:
      return load_little_endian<double>(p);
  }
  return 0;
}

// Reads every element of a binary body; vertices go to `scan`.
Status read_binary_body(const std::string& file, std::string_view body, const PlyHeader& header,
                        const VertexLayout& layout, OmniScan& scan) {
  const auto* p = reinterpret_cast<const unsigned char*>(body.data());
  const auto* end = p + body.size();
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty()) continue;  // holds no data, however large its count
    const bool is_vertex = element.name == "vertex";
    if (is_vertex) scan.points.reserve(std::min<std::uint64_t>(element.count, body.size()));
    std::vector<double> values(element.properties.size());
    for (std::uint64_t i = 0; i < element.count; ++i) {
      auto at = [&] {
        return file + ": " + element.name + " " + std::to_string(i) + " (byte " +
               std::to_string(header.body_offset +
                              (p - reinterpret_cast<const unsigned char*>(body.data()))) +
               "): ";
      };
      auto truncated = [&] {
        return Error{at() + "file ends inside the body (truncated, or the header declares " +
                     std::to_string(element.count) + " " + element.name + " elements)"};
      };
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& prop = element.properties[k];
        if (prop.list_count_type) {
          const std::size_t count_bytes = type_size(*prop.list_count_type);
          if (static_cast<std::size_t>(end - p) < count_bytes) return truncated();
          const double n = load_scalar(*prop.list_count_type, p);
          if (n < 0) return Error{at() + "negative list length in '" + prop.name + "'"};
          p += count_bytes;
          const std::uint64_t list_bytes = static_cast<std::uint64_t>(n) * type_size(prop.type);
          if (static_cast<std::uint64_t>(end - p) < list_bytes) return truncated();
          p += list_bytes;
          continue;
        }
        const std::size_t size = type_size(prop.type);
        if (static_cast<std::size_t>(end - p) < size) return truncated();
        values[k] = load_scalar(prop.type, p);
        p += size;
      }
      if (is_vertex) {
        ScanPoint point;
        if (auto reason = make_point(values, layout, point)) return Error{at() + *reason};
        scan.points.push_back(point);
      }
    }
  }
  if (p != end) {
    return Error{file + ": " + std::to_string(end - p) +
                 " bytes after the last element (the header's element counts are wrong)"};
  }
  return ok_status();
}

Result<double> parse_ascii_value(std::string_view token) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec == std::errc::result_out_of_range) return Error{"'" + std::string(token) + "' is out of range"};
  if (ec != std::errc() || ptr != token.data() + token.size()) {
    return Error{"'" + std::string(token) + "' is not a number"};
  }
  if (std::isnan(v)) return Error{"value is NaN"};
  return v;
}

// Reads an ascii body: one line per element instance, as every writer does.
Status read_ascii_body(const std::string& file, std::string_view body, const PlyHeader& header,
                       const VertexLayout& layout, OmniScan& scan) {
  std::size_t pos = 0;
  int line_no = header.body_first_line - 1;
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty()) continue;  // holds no data, however large its count
    const bool is_vertex = element.name == "vertex";
    if (is_vertex) scan.points.reserve(std::min<std::uint64_t>(element.count, body.size()));
    std::vector<double> values(element.properties.size());
    for (std::uint64_t i = 0; i < element.count; ++i) {
      std::optional<std::string_view> line;
      std::vector<std::string_view> words;
      while (words.empty()) {  // blank lines carry no element
        line = next_line(body, pos);
        if (!line) {
          return Error{file + ": body ends after " + std::to_string(i) + " of " +
                       std::to_string(element.count) + " " + element.name +
                       " elements (truncated, or a wrong count in the header)"};
        }
        ++line_no;
        words = split_words(*line);
      }
      const std::string at =
          file + ":" + std::to_string(line_no) + ": " + element.name + " " + std::to_string(i) + ": ";
      std::size_t w = 0;
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& prop = element.properties[k];
        if (w >= words.size()) {
          return Error{at + "too few values (property '" + prop.name + "' missing)"};
        }
        auto v = parse_ascii_value(words[w++]);
        if (!v) return Error{at + "property '" + prop.name + "': " + v.error().message};
        if (!prop.list_count_type) {
          values[k] = *v;
          continue;
        }
        if (*v < 0 || *v != std::floor(*v))
          return Error{at + "list length of '" + prop.name + "' is not a count"};
        const auto n = static_cast<std::uint64_t>(*v);
        if (words.size() - w < n)
          return Error{at + "list '" + prop.name + "' has fewer items than its length"};
        for (std::uint64_t j = 0; j < n; ++j) {
          if (auto item = parse_ascii_value(words[w++]); !item) {
            return Error{at + "list '" + prop.name + "': " + item.error().message};
          }
        }
      }
      if (w != words.size()) {
        return Error{at + "expected " + std::to_string(w) + " values, found " + std::to_string(words.size())};
      }
      if (is_vertex) {
        ScanPoint point;
        if (auto reason = make_point(values, layout, point)) return Error{at + *reason};
        scan.points.push_back(point);
      }
    }
  }
  while (const auto line = next_line(body, pos)) {
    ++line_no;
    if (!split_words(*line).empty()) {
      return Error{file + ":" + std::to_string(line_no) +
                   ": data after the last element (the header's element counts are wrong)"};
    }
  }
  return ok_status();
}

}  // namespace

Result<OmniScan> read_ply(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{file + ": cannot open PLY file (missing or unreadable)"};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error{file + ": read error"};

  auto header = parse_header(file, text);
  if (!header) return header.error();
  const PlyElement* vertex = nullptr;
  for (const PlyElement& e : header->elements) {
    if (e.name == "vertex") vertex = &e;
  }
  if (!vertex) return Error{file + ": no element vertex in the header"};
  auto layout = vertex_layout(file, *vertex);
  if (!layout) return layout.error();

  OmniScan scan;
  const std::string_view body = std::string_view(text).substr(header->body_offset);
  Status body_status = header->binary ? read_binary_body(file, body, *header, *layout, scan)
                                      : read_ascii_body(file, body, *header, *layout, scan);
  if (!body_status) return body_status.error();
  return scan;
}

}  // namespace lineloc

#include "drivers/can_odometry/can_odometry_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <initializer_list>
#include <string_view>

namespace lineloc::drivers {
namespace {

// Reads typed values out of YAML nodes, remembering the first problem with its key path and line.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  bool failed() const { return !error_.empty(); }
  Error error() const { return Error{error_}; }

  void fail(const YAML::Node& node, const std::string& path, const std::string& reason) {
    if (failed()) return;
    error_ = source_;
    if (node.IsDefined() && node.Mark().line >= 0) error_ += ":" + std::to_string(node.Mark().line + 1);
    error_ += ": " + path + ": " + reason;
  }

  // A map node whose keys are all in `allowed`.
  bool map(const YAML::Node& node, const std::string& path, std::initializer_list<std::string_view> allowed) {
    if (!node.IsMap()) {
      fail(node, path, "expected a mapping");
      return false;
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      bool known = false;
      for (std::string_view a : allowed) known = known || a == key;
      if (!known) fail(kv.first, path + "." + key, "unknown key");
    }
    return !failed();
  }

  void number(const YAML::Node& parent, const std::string& path, const char* key, double& out) {
    const YAML::Node n = parent[key];
    if (!n) return;
    const std::string s = scalar(n, path + "." + key);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0') return fail(n, path + "." + key, "expected a number, got '" + s + "'");
    out = v;
  }

  // Decimal or 0x-prefixed hexadecimal, as CAN ids are usually written.
  void integer(const YAML::Node& parent, const std::string& path, const char* key, int64_t& out) {
    const YAML::Node n = parent[key];
    if (!n) return;
    const std::string s = scalar(n, path + "." + key);
    const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, hex ? 16 : 10);
    if (s.empty() || *end != '\0' || errno == ERANGE) {
      return fail(n, path + "." + key, "expected an integer, got '" + s + "'");
    }
    out = v;
  }

  void text(const YAML::Node& parent, const std::string& path, const char* key, std::string& out) {
    const YAML::Node n = parent[key];
    if (n) out = scalar(n, path + "." + key);
  }

  void boolean(const YAML::Node& parent, const std::string& path, const char* key, bool& out) {
    const YAML::Node n = parent[key];
    if (!n) return;
    const std::string s = scalar(n, path + "." + key);
    if (s == "true") {
      out = true;
    } else if (s == "false") {
      out = false;
    } else {
      fail(n, path + "." + key, "expected true or false, got '" + s + "'");
    }
  }

 private:
  std::string scalar(const YAML::Node& n, const std::string& path) {
    if (!n.IsScalar()) {
      fail(n, path, "expected a scalar value");
      return {};
    }
    return n.Scalar();
  }

  std::string source_;
  std::string error_;
};

void read_counter_field(Reader& r, const YAML::Node& can, const char* wheel, CounterField& f) {
  const std::string path = std::string("odometry.can.") + wheel;
  const YAML::Node n = can[wheel];
  if (!n) return;
  if (!r.map(n, path, {"offset", "bytes", "endian", "signed"})) return;
  int64_t offset = f.offset, bytes = f.bytes;
  r.integer(n, path, "offset", offset);
  r.integer(n, path, "bytes", bytes);
  // Range-check here so the narrowing below cannot wrap a huge value into a valid one.
  if (offset < 0 || offset > 7) r.fail(n["offset"], path + ".offset", "must be 0..7");
  if (bytes < 1 || bytes > 4) r.fail(n["bytes"], path + ".bytes", "must be 1..4");
  f.offset = static_cast<int>(offset);
  f.bytes = static_cast<int>(bytes);
  std::string endian = f.order == ByteOrder::kLittle ? "little" : "big";
  r.text(n, path, "endian", endian);
  if (endian == "little") {
    f.order = ByteOrder::kLittle;
  } else if (endian == "big") {
    f.order = ByteOrder::kBig;
  } else {
    r.fail(n["endian"], path + ".endian", "expected little or big, got '" + endian + "'");
  }
  r.boolean(n, path, "signed", f.is_signed);
}

}  // namespace

Status check_config(const CanOdometryConfig& c) {
  if (c.interface.empty()) return Error{"odometry.can.interface: must not be empty"};
  if (Status s = check_layout(c.layout); !s) return s;
  if (!(c.ticks_per_metre_left > 0)) return Error{"odometry.ticks_per_metre.left: must be > 0"};
  if (!(c.ticks_per_metre_right > 0)) return Error{"odometry.ticks_per_metre.right: must be > 0"};
  if (!(c.track_width > 0)) return Error{"odometry.track_width: must be > 0"};
  if (!(c.timeout > 0)) return Error{"odometry.timeout: must be > 0"};
  return ok_status();
}

namespace {

Result<CanOdometryConfig> parse_section(const YAML::Node& root, const std::string& source) {
  Reader r(source);
  CanOdometryConfig c;
  if (!root.IsMap() || !root["odometry"]) return Error{source + ": no 'odometry:' section"};
  const YAML::Node odo = root["odometry"];
  if (!r.map(odo, "odometry", {"can", "ticks_per_metre", "track_width", "timeout"})) return r.error();
  if (const YAML::Node can = odo["can"]) {
    if (!r.map(can, "odometry.can", {"interface", "frame_id", "left", "right"})) return r.error();
    r.text(can, "odometry.can", "interface", c.interface);
    int64_t id = c.layout.frame_id;
    r.integer(can, "odometry.can", "frame_id", id);
    if (id < 0 || id > 0xFFFFFFFFLL) r.fail(can["frame_id"], "odometry.can.frame_id", "out of range");
    c.layout.frame_id = static_cast<uint32_t>(id);
    read_counter_field(r, can, "left", c.layout.left);
    read_counter_field(r, can, "right", c.layout.right);
  }
  if (const YAML::Node tpm = odo["ticks_per_metre"]) {
    if (r.map(tpm, "odometry.ticks_per_metre", {"left", "right"})) {
      r.number(tpm, "odometry.ticks_per_metre", "left", c.ticks_per_metre_left);
      r.number(tpm, "odometry.ticks_per_metre", "right", c.ticks_per_metre_right);
    }
  }
  r.number(odo, "odometry", "track_width", c.track_width);
  r.number(odo, "odometry", "timeout", c.timeout);
  if (r.failed()) return r.error();
  if (Status s = check_config(c); !s) return Error{source + ": " + s.error().message};
  return c;
}

}  // namespace

Result<CanOdometryConfig> parse_odometry_config(const YAML::Node& root, const std::string& source) {
  try {
    return parse_section(root, source);
  } catch (const YAML::Exception& e) {  // e.g. a key that is itself a mapping
    return Error{source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
}

Result<CanOdometryConfig> parse_odometry_config_text(const std::string& yaml, const std::string& source) {
  try {
    return parse_odometry_config(YAML::Load(yaml), source);
  } catch (const YAML::Exception& e) {
    return Error{source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
}

Result<CanOdometryConfig> load_odometry_config(const std::string& path) {
  try {
    return parse_odometry_config(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    return Error{path + ": cannot read the file"};
  } catch (const YAML::Exception& e) {
    return Error{path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
}

}  // namespace lineloc::drivers

#include "core/common/yaml_fields.hpp"

#include <cmath>
#include <sstream>

namespace lineloc {

namespace {

std::string line_of(const YAML::Node& n) {
  const int line = n.Mark().line;
  return line >= 0 ? std::to_string(line + 1) : "?";
}

std::string join(std::initializer_list<std::string_view> words) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

}  // namespace

YamlSection::YamlSection(YAML::Node node, std::string path, std::string source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}

std::string YamlSection::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlSection::where(const std::string& key) const {
  const YAML::Node v = node_ && node_.IsMap() ? node_[key] : YAML::Node();
  const YAML::Node& at = v ? v : node_;
  return source_ + ":" + (at ? line_of(at) : std::string("?")) + ": " + path_of(key);
}

Status YamlSection::expect(std::initializer_list<std::string_view> known) const {
  if (!node_ || node_.IsNull()) return ok_status();
  if (!node_.IsMap()) {
    return Error{source_ + ":" + line_of(node_) + ": " + (path_.empty() ? "the document" : path_) +
                 ": expected a mapping of keys"};
  }
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    bool found = false;
    for (std::string_view k : known) found = found || k == key;
    if (!found) {
      return Error{source_ + ":" + line_of(kv.first) + ": " + path_of(key) +
                   ": unknown key (known here: " + join(known) + ")"};
    }
  }
  return ok_status();
}

bool YamlSection::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YamlSection YamlSection::section(const std::string& key) const {
  return YamlSection(has(key) ? node_[key] : YAML::Node(), path_of(key), source_);
}

Result<YAML::Node> YamlSection::scalar(const std::string& key) const {
  YAML::Node v = node_[key];
  if (!v.IsScalar()) return Error{where(key) + ": expected a single value"};
  return v;
}

Status YamlSection::read(const std::string& key, double& out, double min, double max) const {
  if (!has(key)) return ok_status();
  auto v = scalar(key);
  if (!v.ok()) return v.error();
  double d = 0;
  try {
    d = v->as<double>();
  } catch (const YAML::Exception&) {
    return Error{where(key) + ": '" + v->Scalar() + "' is not a number"};
  }
  if (!std::isfinite(d)) return Error{where(key) + ": must be a finite number"};
  if (d < min || d > max) {
    std::ostringstream s;
    s << where(key) << ": " << d << " is out of range [" << min << ", " << max << "]";
    return Error{s.str()};
  }
  out = d;
  return ok_status();
}

Status YamlSection::read(const std::string& key, int& out, int min, int max) const {
  if (!has(key)) return ok_status();
  auto v = scalar(key);
  if (!v.ok()) return v.error();
  long long i = 0;
  try {
    i = v->as<long long>();
  } catch (const YAML::Exception&) {
    return Error{where(key) + ": '" + v->Scalar() + "' is not an integer"};
  }
  if (i < min || i > max) {
    return Error{where(key) + ": " + std::to_string(i) + " is out of range [" + std::to_string(min) + ", " +
                 std::to_string(max) + "]"};
  }
  out = static_cast<int>(i);
  return ok_status();
}

Status YamlSection::read(const std::string& key, uint64_t& out) const {
  if (!has(key)) return ok_status();
  auto v = scalar(key);
  if (!v.ok()) return v.error();
  if (!v->Scalar().empty() && v->Scalar()[0] == '-') return Error{where(key) + ": must not be negative"};
  try {
    out = v->as<uint64_t>();
  } catch (const YAML::Exception&) {
    return Error{where(key) + ": '" + v->Scalar() + "' is not a non-negative integer"};
  }
  return ok_status();
}

Status YamlSection::read(const std::string& key, bool& out) const {
  if (!has(key)) return ok_status();
  auto v = scalar(key);
  if (!v.ok()) return v.error();
  try {
    out = v->as<bool>();
  } catch (const YAML::Exception&) {
    return Error{where(key) + ": '" + v->Scalar() + "' is not true or false"};
  }
  return ok_status();
}

Status YamlSection::read(const std::string& key, std::string& out) const {
  if (!has(key)) return ok_status();
  auto v = scalar(key);
  if (!v.ok()) return v.error();
  out = v->Scalar();
  return ok_status();
}

Status YamlSection::read(const std::string& key, std::vector<int>& out, int min, int max) const {
  if (!has(key)) return ok_status();
  const YAML::Node v = node_[key];
  if (!v.IsSequence()) return Error{where(key) + ": expected a list of integers"};
  std::vector<int> values;
  for (std::size_t i = 0; i < v.size(); ++i) {
    long long x = 0;
    try {
      x = v[i].as<long long>();
    } catch (const YAML::Exception&) {
      return Error{where(key) + "[" + std::to_string(i) + "]: not an integer"};
    }
    if (x < min || x > max) {
      return Error{where(key) + "[" + std::to_string(i) + "]: " + std::to_string(x) + " is out of range [" +
                   std::to_string(min) + ", " + std::to_string(max) + "]"};
    }
    values.push_back(static_cast<int>(x));
  }
  out = std::move(values);
  return ok_status();
}

Status YamlSection::read_choice(const std::string& key, std::string& out,
                                std::initializer_list<std::string_view> choices) const {
  std::string v = out;
  if (Status s = read(key, v); !s.ok()) return s;
  for (std::string_view c : choices) {
    if (c == v) {
      out = v;
      return ok_status();
    }
  }
  return Error{where(key) + ": '" + v + "' is not one of: " + join(choices)};
}

}  // namespace lineloc

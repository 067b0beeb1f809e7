#include "daemon/process/saved_state.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace lineloc::daemon {
namespace {

using nlohmann::json;

std::string fnv1a64(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[32];
  std::snprintf(out, sizeof out, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return out;
}

// The field reader: each getter names the field and what was wrong with it.
struct Reader {
  std::string file;

  Error error(const std::string& field, const std::string& why) const {
    return Error{file + ": " + field + ": " + why};
  }

  Result<const json*> member(const json& object, const char* key, const std::string& field) const {
    auto it = object.find(key);
    if (it == object.end()) return error(field, "missing");
    return &*it;
  }
  Result<double> number(const json& object, const char* key, const std::string& field) const {
    auto v = member(object, key, field);
    if (!v) return v.error();
    if (!(*v)->is_number()) return error(field, "not a number (" + (*v)->dump() + ")");
    const double d = (*v)->get<double>();
    if (!std::isfinite(d)) return error(field, "not finite");
    return d;
  }
  Result<std::string> text(const json& object, const char* key, const std::string& field) const {
    auto v = member(object, key, field);
    if (!v) return v.error();
    if (!(*v)->is_string() || (*v)->get<std::string>().empty()) return error(field, "not a non-empty string");
    return (*v)->get<std::string>();
  }
};

Status validate_covariance(const std::array<double, 9>& c, const std::string& prefix) {
  for (int i = 0; i < 9; ++i) {
    if (!std::isfinite(c[i])) return Error{prefix + "covariance[" + std::to_string(i) + "] is not finite"};
  }
  for (int i = 0; i < 3; ++i) {
    if (c[i * 4] < 0)
      return Error{prefix + "covariance: diagonal entry " + std::to_string(i) + " is negative"};
    for (int j = i + 1; j < 3; ++j) {
      const double a = c[i * 3 + j], b = c[j * 3 + i];
      if (std::abs(a - b) > 1e-9 * std::max({1.0, std::abs(a), std::abs(b)})) {
        return Error{prefix + "covariance: not symmetric (entry " + std::to_string(i * 3 + j) + " is " +
                     std::to_string(a) + ", entry " + std::to_string(j * 3 + i) + " is " + std::to_string(b) +
                     ")"};
      }
    }
  }
  return ok_status();
}

}  // namespace

Result<MapIdentity> identify_map_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot read the map file to identify it"};
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return Error{path.string() + ": read error while identifying the map file"};
  return MapIdentity{path.string(), fnv1a64(bytes.str())};
}

Status validate_saved_state(const SavedState& s) {
  const std::pair<const char*, double> numbers[] = {
      {"pose.x", s.x}, {"pose.y", s.y}, {"pose.theta", s.theta}, {"t_unix", s.t_unix}, {"t_mono", s.t_mono}};
  for (const auto& [field, value] : numbers) {
    if (std::isnan(value)) return Error{std::string(field) + " is NaN"};
    if (!std::isfinite(value)) return Error{std::string(field) + " is infinite"};
  }
  if (Status c = validate_covariance(s.cov, ""); !c) return c;
  if (s.map.path.empty() || s.map.digest.empty()) return Error{"map: path and digest are required"};
  return ok_status();
}

std::string encode_saved_state(const SavedState& s) {
  json j = {{"lineloc_state", kSavedStateVersion},
            {"pose", {{"x", s.x}, {"y", s.y}, {"theta", s.theta}}},
            {"covariance", s.cov},
            {"converged", s.converged},
            {"t_unix", s.t_unix},
            {"t_mono", s.t_mono},
            {"map", {{"path", s.map.path}, {"digest", s.map.digest}}}};
  return j.dump() + "\n";
}

Result<SavedState> decode_saved_state(std::string_view text, std::string_view file) {
  const Reader r{std::string(file)};
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Error{r.file + ": not valid JSON (corrupt or truncated)"};
  if (!j.is_object()) return Error{r.file + ": not a JSON object"};

  auto version = r.member(j, "lineloc_state", "lineloc_state");
  if (!version) return Error{version.error().message + " (not a lineloc state file)"};
  if (!(*version)->is_number_integer() || (*version)->get<int64_t>() != kSavedStateVersion) {
    return r.error("lineloc_state", "version " + (*version)->dump() +
                                        " is not supported (this linelocd reads version " +
                                        std::to_string(kSavedStateVersion) + ")");
  }

  SavedState s;
  auto pose = r.member(j, "pose", "pose");
  if (!pose) return pose.error();
  if (!(*pose)->is_object()) return r.error("pose", "not an object");
  std::pair<const char*, double*> pose_fields[] = {{"x", &s.x}, {"y", &s.y}, {"theta", &s.theta}};
  for (auto& [key, out] : pose_fields) {
    auto v = r.number(**pose, key, std::string("pose.") + key);
    if (!v) return v.error();
    *out = *v;
  }

  auto cov = r.member(j, "covariance", "covariance");
  if (!cov) return cov.error();
  if (!(*cov)->is_array() || (*cov)->size() != 9) return r.error("covariance", "not an array of 9 numbers");
  for (std::size_t i = 0; i < 9; ++i) {
    const json& v = (**cov)[i];
    if (!v.is_number())
      return r.error("covariance[" + std::to_string(i) + "]", "not a number (" + v.dump() + ")");
    s.cov[i] = v.get<double>();
  }
  if (Status c = validate_covariance(s.cov, r.file + ": "); !c) return c.error();

  auto converged = r.member(j, "converged", "converged");
  if (!converged) return converged.error();
  if (!(*converged)->is_boolean())
    return r.error("converged", "not true or false (" + (*converged)->dump() + ")");
  s.converged = (*converged)->get<bool>();

  auto t_unix = r.number(j, "t_unix", "t_unix");
  if (!t_unix) return t_unix.error();
  auto t_mono = r.number(j, "t_mono", "t_mono");
  if (!t_mono) return t_mono.error();
  s.t_unix = *t_unix;
  s.t_mono = *t_mono;

  auto map = r.member(j, "map", "map");
  if (!map) return map.error();
  if (!(*map)->is_object()) return r.error("map", "not an object");
  auto path = r.text(**map, "path", "map.path");
  if (!path) return path.error();
  auto digest = r.text(**map, "digest", "map.digest");
  if (!digest) return digest.error();
  s.map = {*path, *digest};
  return s;
}

Status check_same_map(const SavedState& state, const MapIdentity& running, std::string_view file) {
  if (state.map.digest == running.digest) return ok_status();
  const std::string where(file);
  if (state.map.path == running.path) {
    return Error{where + ": saved against map " + state.map.path + " (" + state.map.digest +
                 "), which has changed since (now " + running.digest + ")"};
  }
  return Error{where + ": saved against map " + state.map.path + " (" + state.map.digest +
               "), the daemon runs " + running.path + " (" + running.digest + ")"};
}

}  // namespace lineloc::daemon

#include "core/stereo/stereo_options_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <variant>

namespace lineloc {

namespace {

using StereoTarget = std::variant<double*, int*, bool*, SgbmMode*>;
using StereoTable = std::map<std::string, StereoTarget>;

std::string stereo_where(const std::string& source, const YAML::Node& n) {
  return source + ":" + std::to_string(n.Mark().line + 1);
}

Status read_stereo_scalar(const YAML::Node& n, const StereoTarget& t, const std::string& path,
                          const std::string& source) {
  if (!n.IsScalar()) return Error{stereo_where(source, n) + ": " + path + ": expected a scalar value"};
  try {
    if (auto* d = std::get_if<double*>(&t)) {
      **d = n.as<double>();
    } else if (auto* i = std::get_if<int*>(&t)) {
      **i = n.as<int>();
    } else if (auto* b = std::get_if<bool*>(&t)) {
      **b = n.as<bool>();
    } else if (auto* m = std::get_if<SgbmMode*>(&t)) {
      const auto mode = parse_sgbm_mode(n.as<std::string>());
      if (!mode) {
        return Error{stereo_where(source, n) + ": " + path + ": unknown mode '" + n.Scalar() +
                     "' (expected sgbm, sgbm_3way, hh or hh4)"};
      }
      **m = *mode;
    }
  } catch (const YAML::Exception&) {
    return Error{stereo_where(source, n) + ": " + path + ": '" + n.Scalar() + "' is not a valid value"};
  }
  return ok_status();
}

Status read_table(const YAML::Node& node, const StereoTable& table,
                  const std::map<std::string, StereoTable>& sections, const std::string& path,
                  const std::string& source) {
  if (!node.IsMap()) return Error{stereo_where(source, node) + ": " + path + ": expected a mapping"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string key_path = path + "." + key;
    if (auto it = table.find(key); it != table.end()) {
      if (Status s = read_stereo_scalar(kv.second, it->second, key_path, source); !s.ok()) return s;
    } else if (auto sit = sections.find(key); sit != sections.end()) {
      if (Status s = read_table(kv.second, sit->second, {}, key_path, source); !s.ok()) return s;
    } else {
      return Error{stereo_where(source, kv.first) + ": " + key_path + ": unknown key"};
    }
  }
  return ok_status();
}

}  // namespace

Result<StereoOptions> stereo_options_from_yaml(const YAML::Node& node, const std::string& source) {
  StereoOptions o;
  if (!node || node.IsNull()) return o;
  DisparityOptions& d = o.disparity;
  ReprojectionOptions& r = o.reprojection;
  ColumnFitOptions& c = o.column_fit;
  const StereoTable top{{"scale", &o.scale}};
  const std::map<std::string, StereoTable> sections{
      {"disparity",
       {{"mode", &d.mode},
        {"min_disparity", &d.min_disparity},
        {"num_disparities", &d.num_disparities},
        {"block_size", &d.block_size},
        {"p1_factor", &d.p1_factor},
        {"p2_factor", &d.p2_factor},
        {"uniqueness_ratio", &d.uniqueness_ratio},
        {"speckle_window", &d.speckle_window},
        {"speckle_range", &d.speckle_range},
        {"disp12_max_diff", &d.disp12_max_diff},
        {"pre_filter_cap", &d.pre_filter_cap},
        {"texture_threshold", &d.texture_threshold},
        {"wls", &d.wls},
        {"wls_lambda", &d.wls_lambda},
        {"wls_sigma", &d.wls_sigma},
        {"wls_min_confidence", &d.wls_min_confidence},
        {"fill_median", &d.fill_median}}},
      {"column_fit",
       {{"enabled", &c.enabled},
        {"max_jump_px", &c.max_jump_px},
        {"max_gap_px", &c.max_gap_px},
        {"min_run_px", &c.min_run_px},
        {"max_rms_px", &c.max_rms_px},
        {"correlation_px", &c.correlation_px},
        {"min_sigma_factor", &c.min_sigma_factor},
        {"max_slant", &c.max_slant}}},
      {"reprojection",
       {{"min_range", &r.min_range},
        {"max_range", &r.max_range},
        {"sigma_disparity_px", &r.sigma_disparity_px},
        {"stride", &r.stride}}},
  };
  if (Status s = read_table(node, top, sections, "stereo", source); !s.ok()) return s.error();
  if (Status s = validate(o); !s.ok()) return Error{source + ": stereo." + s.error().message};
  return o;
}

Result<StereoOptions> load_stereo_options(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    return Error{file.string() + ": cannot read file"};
  } catch (const YAML::Exception& e) {
    return Error{file.string() + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg};
  }
  if (!root.IsMap() && !root.IsNull()) return Error{file.string() + ": expected a mapping at the top level"};
  return stereo_options_from_yaml(root["stereo"], file.string());
}

}  // namespace lineloc

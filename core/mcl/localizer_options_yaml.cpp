#include "core/mcl/localizer_options_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string_view>
#include <variant>

namespace lineloc {

namespace {

using Target = std::variant<double*, int*, bool*, SensorModel*>;
using Table = std::map<std::string, Target>;

std::string option_where(const std::string& source, const YAML::Node& n) {
  return source + ":" + std::to_string(n.Mark().line + 1);
}

Status read_scalar(const YAML::Node& n, const Target& t, const std::string& path, const std::string& source) {
  if (!n.IsScalar()) return Error{option_where(source, n) + ": " + path + ": expected a scalar value"};
  try {
    if (auto* d = std::get_if<double*>(&t)) {
      **d = n.as<double>();
    } else if (auto* i = std::get_if<int*>(&t)) {
      **i = n.as<int>();
    } else if (auto* b = std::get_if<bool*>(&t)) {
      **b = n.as<bool>();
    } else if (auto* m = std::get_if<SensorModel*>(&t)) {
      const std::string v = n.as<std::string>();
      if (v == "likelihood_field") {
        **m = SensorModel::kLikelihoodField;
      } else if (v == "paper") {
        **m = SensorModel::kPaper;
      } else {
        return Error{option_where(source, n) + ": " + path + ": unknown sensor model '" + v +
                     "' (expected likelihood_field or paper)"};
      }
    }
  } catch (const YAML::Exception&) {
    return Error{option_where(source, n) + ": " + path + ": '" + n.Scalar() + "' is not a valid value"};
  }
  return ok_status();
}

constexpr std::string_view kRoot = "localization";

// "localization.samples.shape" -> "samples.shape"
std::string relative(const std::string& key_path) { return key_path.substr(kRoot.size() + 1); }

Status read_section(const YAML::Node& node, const Table& table, const std::map<std::string, Table>& sections,
                    const std::string& path, const std::string& source) {
  if (!node.IsMap()) return Error{option_where(source, node) + ": " + path + ": expected a mapping"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string key_path = path + "." + key;
    if (auto it = table.find(key); it != table.end()) {
      if (Status s = read_scalar(kv.second, it->second, key_path, source); !s.ok()) return s;
    } else if (auto sit = sections.find(relative(key_path)); sit != sections.end()) {
      // Sections nest by their dotted path ("samples.shape" is the "shape" mapping inside "samples").
      if (Status s = read_section(kv.second, sit->second, sections, key_path, source); !s.ok()) return s;
    } else {
      return Error{option_where(source, kv.first) + ": " + key_path + ": unknown key"};
    }
  }
  return ok_status();
}

}  // namespace

Result<LocalizerOptions> localizer_options_from_yaml(const YAML::Node& node, const std::string& source) {
  LocalizerOptions o;
  if (!node || node.IsNull()) return o;
  const Table top{{"sensor_model", &o.sensor_model},
                  {"initial_particles", &o.initial_particles},
                  {"local_search_sigmas", &o.local_search_sigmas},
                  {"inside_penalty", &o.inside_penalty}};
  auto search_table = [](GlobalSearchOptions& s) {
    return Table{{"position_step", &s.position_step},
                 {"heading_step_deg", &s.heading_step_deg},
                 {"sigma", &s.sigma},
                 {"max_samples", &s.max_samples},
                 {"top_k", &s.top_k}};
  };
  const std::map<std::string, Table> sections{
      {"field",
       {{"resolution", &o.field.resolution},
        {"margin", &o.field.margin},
        {"inside_margin", &o.field.inside_margin},
        {"hide_interior_walls", &o.field.hide_interior_walls},
        {"interior_wall_reach", &o.field.interior_wall_reach}}},
      {"likelihood",
       {{"sigma_disparity_px", &o.likelihood.sigma_disparity_px},
        {"focal_px", &o.likelihood.focal_px},
        {"baseline_m", &o.likelihood.baseline_m},
        {"min_sigma", &o.likelihood.min_sigma},
        {"map_sigma", &o.likelihood.map_sigma},
        {"floor", &o.likelihood.floor},
        {"quadrature_sigma", &o.likelihood.quadrature_sigma},
        {"inside_penalty", &o.likelihood.inside_penalty},
        {"inside_floor_only", &o.likelihood.inside_floor_only},
        {"search_inside_floor_only", &o.likelihood.search_inside_floor_only},
        {"see_through_penalty", &o.likelihood.see_through_penalty},
        {"free_cell", &o.likelihood.free_cell},
        {"free_clearance", &o.likelihood.free_clearance},
        {"free_ratio", &o.likelihood.free_ratio},
        {"unseen_wall_cost", &o.likelihood.unseen_wall_cost},
        {"unseen_wall_spacing", &o.likelihood.unseen_wall_spacing},
        {"unseen_wall_seen_radius", &o.likelihood.unseen_wall_seen_radius}}},
      {"likelihood.building_balance",
       {{"enabled", &o.likelihood.building_balance.enabled},
        {"building_sigma", &o.likelihood.building_balance.building_sigma},
        {"match_distance", &o.likelihood.building_balance.match_distance}}},
      {"samples",
       {{"min_height", &o.samples.min_height},
        {"max_height", &o.samples.max_height},
        {"min_range", &o.samples.min_range},
        {"max_range", &o.samples.max_range},
        {"voxel", &o.samples.voxel},
        {"min_building", &o.samples.min_building},
        {"max_samples", &o.samples.max_samples},
        {"use_building", &o.samples.use_building},
        {"spread_weighting", &o.samples.spread_weighting}}},
      {"samples.shape",
       {{"radius", &o.samples.shape.radius},
        {"wall_thickness", &o.samples.shape.wall_thickness},
        {"range_noise_per_m2", &o.samples.shape.range_noise_per_m2},
        {"tolerance", &o.samples.shape.tolerance},
        {"min_neighbours", &o.samples.shape.min_neighbours}}},
      {"motion",
       {{"x_per_metre", &o.motion.x_per_metre},
        {"y_per_metre", &o.motion.y_per_metre},
        {"theta_deg_per_metre", &o.motion.theta_deg_per_metre},
        {"theta_deg_per_degree", &o.motion.theta_deg_per_degree},
        {"min_xy", &o.motion.min_xy},
        {"min_theta_deg", &o.motion.min_theta_deg}}},
      {"kld",
       {{"epsilon", &o.kld.epsilon},
        {"z_quantile", &o.kld.z_quantile},
        {"bin_xy", &o.kld.bin_xy},
        {"bin_theta_deg", &o.kld.bin_theta_deg},
        {"min_particles", &o.kld.min_particles},
        {"max_particles", &o.kld.max_particles}}},
      {"tempering",
       {{"evidence", &o.tempering.evidence},
        {"stage_ess", &o.tempering.stage_ess},
        {"max_stages", &o.tempering.max_stages},
        {"move_max_xy", &o.tempering.move_max_xy},
        {"move_min_xy", &o.tempering.move_min_xy},
        {"move_max_theta_deg", &o.tempering.move_max_theta_deg},
        {"move_min_theta_deg", &o.tempering.move_min_theta_deg},
        {"move_prior", &o.tempering.move_prior},
        {"resample_ess", &o.tempering.resample_ess},
        {"shrink_below", &o.tempering.shrink_below}}},
      {"recovery",
       {{"enabled", &o.recovery.enabled},
        {"alpha_slow", &o.recovery.alpha_slow},
        {"alpha_fast", &o.recovery.alpha_fast},
        {"min_inject", &o.recovery.min_inject},
        {"max_inject", &o.recovery.max_inject},
        {"inject_log_penalty", &o.recovery.inject_log_penalty},
        {"min_gain", &o.recovery.min_gain},
        {"min_coverage_gain", &o.recovery.min_coverage_gain},
        {"min_visible_wall", &o.recovery.min_visible_wall},
        {"unconfirmed_wall_cost", &o.recovery.unconfirmed_wall_cost},
        {"challengers", &o.recovery.challengers},
        {"audit_every", &o.recovery.audit_every},
        {"inject_centres", &o.recovery.inject_centres},
        {"challenger_jitter", &o.recovery.challenger_jitter},
        {"confirmations", &o.recovery.confirmations},
        {"near_radius", &o.recovery.near_radius},
        {"stitch_scans", &o.recovery.stitch_scans},
        {"global_audits", &o.recovery.global_audits},
        {"restart_share_rise", &o.recovery.restart_share_rise}}},
      {"recovery.near_search", search_table(o.recovery.near_search)},
      {"odometry_calibration",
       {{"enabled", &o.odometry_calibration.enabled},
        {"prior_drift_deg_per_m", &o.odometry_calibration.prior_drift_deg_per_m},
        {"prior_turn_scale", &o.odometry_calibration.prior_turn_scale},
        {"max_drift_deg_per_m", &o.odometry_calibration.max_drift_deg_per_m},
        {"max_turn_scale", &o.odometry_calibration.max_turn_scale},
        {"residual_noise_deg", &o.odometry_calibration.residual_noise_deg},
        {"gate_deg", &o.odometry_calibration.gate_deg},
        {"min_path_m", &o.odometry_calibration.min_path_m},
        {"forget_metres", &o.odometry_calibration.forget_metres}}},
      {"odometry_scale",
       {{"enabled", &o.odometry_scale.enabled},
        {"prior_sigma", &o.odometry_scale.prior_sigma},
        {"max_scale", &o.odometry_scale.max_scale},
        {"max_position_sigma", &o.odometry_scale.max_position_sigma},
        {"residual_noise", &o.odometry_scale.residual_noise},
        {"gate", &o.odometry_scale.gate},
        {"min_path_m", &o.odometry_scale.min_path_m},
        {"forget_metres", &o.odometry_scale.forget_metres}}},
      {"calibration_trust",
       {{"max_sigma_theta_deg", &o.calibration_trust.max_sigma_theta_deg},
        {"min_mode_weight", &o.calibration_trust.min_mode_weight}}},
      {"mode_floor",
       {{"floor", &o.mode_floor.floor},
        {"min_share", &o.mode_floor.min_share},
        {"max_modes", &o.mode_floor.max_modes},
        {"cell", &o.mode_floor.cell}}},
      {"map_correction",
       {{"enabled", &o.map_correction.enabled},
        {"prior_sigma", &o.map_correction.prior_sigma},
        {"prior_tail", &o.map_correction.prior_tail},
        {"scan_sigma", &o.map_correction.scan_sigma},
        {"min_sigma", &o.map_correction.min_sigma},
        {"pose_sigma", &o.map_correction.pose_sigma},
        {"max_position_sigma", &o.map_correction.max_position_sigma},
        {"match_distance", &o.map_correction.match_distance},
        {"max_offset", &o.map_correction.max_offset},
        {"min_weight", &o.map_correction.min_weight},
        {"apply_step", &o.map_correction.apply_step}}},
      {"estimate",
       {{"cluster_cell", &o.estimate.cluster_cell},
        {"max_hypotheses", &o.estimate.max_hypotheses},
        {"converged_weight", &o.estimate.converged_weight},
        {"converged_sigma_xy", &o.estimate.converged_sigma_xy},
        {"converged_sigma_theta_deg", &o.estimate.converged_sigma_theta_deg}}},
      {"local_search", search_table(o.local_search)},
      {"global_search", search_table(o.global_search)},
  };
  if (Status s = read_section(node, top, sections, std::string(kRoot), source); !s.ok()) return s.error();
  if (Status s = validate(o); !s.ok()) return Error{source + ": " + s.error().message};
  return o;
}

Result<LocalizerOptions> load_localizer_options(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    return Error{file.string() + ": cannot read file"};
  } catch (const YAML::Exception& e) {
    return Error{file.string() + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg};
  }
  if (!root.IsMap() && !root.IsNull()) return Error{file.string() + ": expected a mapping at the top level"};
  return localizer_options_from_yaml(root["localization"], file.string());
}

}  // namespace lineloc

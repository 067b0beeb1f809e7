#include "core/mcl/localizer_options.hpp"

namespace lineloc {

namespace {
Status prefixed(const Status& s, const std::string& prefix) {
  if (s.ok()) return s;
  return Error{prefix + s.error().message};
}
}  // namespace

Status validate(const LocalizerOptions& o) {
  for (const Status& s :
       {prefixed(validate(o.likelihood), "localization."), prefixed(validate(o.samples), "localization."),
        prefixed(validate(o.motion), "localization."),
        prefixed(validate(o.odometry_calibration), "localization."),
        prefixed(validate(o.odometry_scale), "localization."),
        prefixed(validate(o.mode_floor), "localization."), validate(o.map_correction),
        prefixed(validate(o.local_search), "localization.local_"),
        prefixed(validate(o.global_search), "localization.")}) {
    if (!s.ok()) return s;
  }
  const CalibrationTrustOptions& ct = o.calibration_trust;
  if (!(ct.max_sigma_theta_deg > 0 && ct.max_sigma_theta_deg <= 180)) {
    return Error{"localization.calibration_trust.max_sigma_theta_deg must be in (0, 180] degrees"};
  }
  if (!(ct.min_mode_weight >= 0 && ct.min_mode_weight <= 1)) {
    return Error{"localization.calibration_trust.min_mode_weight must be in [0, 1]"};
  }
  const TemperingOptions& t = o.tempering;
  if (!(t.evidence > 0)) return Error{"localization.tempering.evidence must be positive"};
  if (!(t.stage_ess > 0 && t.stage_ess < 1))
    return Error{"localization.tempering.stage_ess must be in (0,1)"};
  if (t.max_stages < 1 || t.max_stages > 50)
    return Error{"localization.tempering.max_stages must be in [1,50]"};
  if (!(t.move_min_xy > 0 && t.move_min_xy <= t.move_max_xy)) {
    return Error{"localization.tempering: need 0 < move_min_xy <= move_max_xy"};
  }
  if (!(t.move_min_theta_deg > 0 && t.move_min_theta_deg <= t.move_max_theta_deg)) {
    return Error{"localization.tempering: need 0 < move_min_theta_deg <= move_max_theta_deg"};
  }
  if (!(t.resample_ess > 0 && t.resample_ess <= 1)) {
    return Error{"localization.tempering.resample_ess must be in (0,1]"};
  }
  if (!(t.shrink_below >= 0 && t.shrink_below <= 1)) {
    return Error{"localization.tempering.shrink_below must be in [0,1]"};
  }
  const RecoveryOptions& r = o.recovery;
  if (!(r.alpha_slow > 0 && r.alpha_slow < r.alpha_fast && r.alpha_fast <= 1)) {
    return Error{"localization.recovery: need 0 < alpha_slow < alpha_fast <= 1"};
  }
  if (!(r.min_inject >= 0 && r.min_inject <= r.max_inject && r.max_inject <= 1)) {
    return Error{"localization.recovery: need 0 <= min_inject <= max_inject <= 1"};
  }
  if (!(r.inject_log_penalty >= 0)) return Error{"localization.recovery.inject_log_penalty must be >= 0"};
  if (!(r.min_gain >= 0)) return Error{"localization.recovery.min_gain must be >= 0"};
  if (!(r.min_visible_wall >= 0)) return Error{"localization.recovery.min_visible_wall must be >= 0"};
  if (!(r.unconfirmed_wall_cost >= 0 && r.unconfirmed_wall_cost <= 1)) {
    return Error{"localization.recovery.unconfirmed_wall_cost must be in [0, 1]"};
  }
  if (r.audit_every < 0) return Error{"localization.recovery.audit_every must be >= 0 (0: never)"};
  if (!(r.near_radius >= 0)) return Error{"localization.recovery.near_radius must be >= 0"};
  if (r.stitch_scans < 1 || r.stitch_scans > 20) {
    return Error{"localization.recovery.stitch_scans must be in [1, 20] (1: search the current scan alone)"};
  }
  if (r.global_audits < 0) return Error{"localization.recovery.global_audits must be >= 0"};
  if (!(r.restart_share_rise > 0 && r.restart_share_rise <= 1)) {
    return Error{"localization.recovery.restart_share_rise must be in (0, 1]"};
  }
  if (Status s = prefixed(validate(r.near_search), "localization.recovery.near_"); !s.ok()) return s;
  if (r.challengers < 1 || r.challenger_jitter < 0 || r.inject_centres < 1 || r.confirmations < 1) {
    return Error{
        "localization.recovery: need challengers >= 1, inject_centres >= 1, challenger_jitter >= 0 and "
        "confirmations >= 1"};
  }
  const KldOptions& k = o.kld;
  if (!(k.epsilon > 0) || !(k.bin_xy > 0) || !(k.bin_theta_deg > 0)) {
    return Error{"localization.kld: epsilon, bin_xy and bin_theta_deg must be positive"};
  }
  if (k.min_particles < 10 || k.min_particles > k.max_particles) {
    return Error{"localization.kld: need 10 <= min_particles <= max_particles"};
  }
  if (o.initial_particles < k.min_particles || o.initial_particles > k.max_particles) {
    return Error{"localization.initial_particles must lie within [kld.min_particles, kld.max_particles]"};
  }
  if (!(o.local_search_sigmas > 0)) return Error{"localization.local_search_sigmas must be positive"};
  if (!(o.inside_penalty >= 0)) return Error{"localization.inside_penalty must be >= 0"};
  if (!(o.field.interior_wall_reach > 0 && o.field.interior_wall_reach <= 5.0)) {
    return Error{"localization.field.interior_wall_reach must be in (0, 5] metres"};
  }
  if (!(o.field.resolution > 0 && o.field.resolution <= 1.0)) {
    return Error{"localization.field.resolution must be in (0, 1] metres"};
  }
  return ok_status();
}

}  // namespace lineloc

#include "sim/session/sim_options.hpp"

namespace lineloc::sim {

Status check_sim_options(const SimOptions& o) {
  if (Status s = check_route_options(o.route); !s) return s;
  if (Status s = check_drive_options(o.drive); !s) return s;
  if (Status s = check_scan_options(o.scan); !s) return s;
  if (Status s = check_map_error_options(o.map_errors); !s) return s;
  const ClassifierOptions& c = o.classifier;
  for (const double rate : {c.building_miss_rate, c.tree_error, c.ground_error, c.clutter_error}) {
    if (!(rate >= 0 && rate <= 1)) return Error{"classifier: error rates must be in [0, 1]"};
  }
  if (!(c.tree_concentration > 0 && c.high_a > 0 && c.high_b > 0 && c.low_a > 0 && c.low_b > 0)) {
    return Error{"classifier: Beta parameters must be > 0"};
  }
  if (!(o.initial_sigma >= 0)) return Error{"sim: the initial sigma must be >= 0"};
  if (o.frames.enabled) {
    if (!o.frames.camera) return Error{"sim: frames need a camera description"};
    if (o.scan.pans_deg.size() > 6) return Error{"sim: frames.txt holds at most 6 views per scan"};
    if (!(o.frames.encoder_sigma_deg >= 0)) return Error{"sim: the encoder noise must be >= 0"};
    if (Status s = check_render_options(o.frames.render); !s) return s;
  }
  return ok_status();
}

}  // namespace lineloc::sim

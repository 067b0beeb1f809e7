#include "core/stereo/stereo_options.hpp"

#include <string>

namespace lineloc {

Status validate(const StereoOptions& o) {
  if (o.scale != 1.0 && o.scale != 0.5)
    return Error{"scale: " + std::to_string(o.scale) + " must be 1.0 or 0.5"};
  if (Status s = validate(o.disparity); !s.ok()) return Error{"disparity." + s.error().message};
  if (Status s = validate(o.column_fit); !s.ok()) return Error{"column_fit." + s.error().message};
  if (Status s = validate(o.reprojection); !s.ok()) return Error{"reprojection." + s.error().message};
  return ok_status();
}

}  // namespace lineloc

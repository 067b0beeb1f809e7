// Runs a session through the localizer: odometry increments between scan stamps, one correction per scan,
// one estimate per scan. Shared by `lineloc replay`, `lineloc demo` and `lineloc suite`.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/common/executor.hpp"
#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "core/mcl/localizer.hpp"
#include "core/session/session.hpp"

namespace lineloc::tools {

struct ScanStep {
  int index = 0;
  int count = 0;
  double t = 0;
  const OmniScan* scan = nullptr;
  const CorrectionReport* report = nullptr;
  const Localizer* localizer = nullptr;
};

struct ReplayOutput {
  std::vector<StampedPose> estimates;  // one per scan that produced an estimate
  std::vector<CorrectionReport> reports;
  double seconds_localizing = 0;  // filled by the caller's clock, if it has one
};

using ScanCallback = std::function<void(const ScanStep&)>;
// Produces scan `index` of the session (e.g. from raw frames through the image path); the default reads
// the scan's PLY.
using ScanLoader = std::function<Result<OmniScan>(int index, const ScanEntry& entry)>;

// `localizer` must have been created for the session's map; it is reset to the session's initial pose.
Result<ReplayOutput> replay_session(const Session& session, Localizer& localizer, const ScanCallback& on_scan,
                                    const ScanLoader& load = {});

}  // namespace lineloc::tools

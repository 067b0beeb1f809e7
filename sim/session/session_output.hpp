// Writes a simulated session as a session v1 folder (DESIGN.md §5), plus ground-truth files the localizer
// does not read: world.yaml (the true buildings, a loadable map), trees.txt and truth.yaml (seed, route,
// kidnapping, odometry and map errors). Writing goes to a temporary folder beside the target, renamed into
// place at the end, so a failure never leaves a half-written session.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "core/common/result.hpp"
#include "sim/session/simulated_session.hpp"

namespace lineloc::sim {

struct WrittenSession {
  std::vector<std::size_t> points_per_scan;
  std::size_t frames = 0;  // raw frames written (lineloc sim --frames)
};

// Called after each scan is written: (scans done, scans in total).
using ScanProgress = std::function<void(std::size_t, std::size_t)>;

// `out` must not exist, or be an empty folder, or `force` must be set (then its contents are replaced).
Result<WrittenSession> write_simulated_session(const SimulatedSession& session,
                                               const std::filesystem::path& out, bool force,
                                               const ScanProgress& progress = {});

// Writes the session's files into the existing, empty folder `dir` (no temporary folder).
Result<WrittenSession> write_session_files(const SimulatedSession& session, const std::filesystem::path& dir,
                                           const ScanProgress& progress = {});

}  // namespace lineloc::sim

// Builds a session's scans from its raw frames (DESIGN.md §5 frames.txt + frames/ + camera.yaml) through
// the image path (core/scan/image_scan_builder), for `lineloc replay` and the stereo benchmarks.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/scan/image_scan_builder.hpp"
#include "core/session/session.hpp"
#include "tools/replay_runner.hpp"

namespace lineloc::tools {

struct FrameScanOptions {
  std::filesystem::path camera;       // empty: the session's camera.yaml
  std::filesystem::path model;        // the classifier; empty with use_classifier: none found is an error
  bool use_classifier = true;         // false: every point building = 1 (the ablation)
  std::filesystem::path stereo_yaml;  // optional `stereo:` options; empty = defaults
};

class FrameScanSource {
 public:
  // Checks that every scan with frames has a readable camera description and consistent views.
  static Result<std::unique_ptr<FrameScanSource>> open(const Session& session,
                                                       const FrameScanOptions& options);

  bool has_frames(int scan) const;
  int views_of(int scan) const;
  // Reads the frames of `scan` and builds its OmniScan; `times` gets the stage breakdown.
  Result<OmniScan> build(int scan, double t, ScanStageTimes* times = nullptr);
  // The frames.txt entries of `scan`, in view order (empty when it has none).
  const std::vector<FrameEntry>& frames_of(int scan) const;
  // The rectified left view of each frame of `scan` (view order, as frames_of): what the classifier sees.
  Result<std::vector<cv::Mat>> rectified_left_views(int scan);
  const ImageScanBuilder& builder() const { return *builder_; }

 private:
  FrameScanSource() = default;
  // Reads the frames of `scan` into buffers_ and describes them as views (pan, tilt in radians).
  Result<std::vector<RawView>> read_views(int scan);
  std::vector<std::vector<FrameEntry>> by_scan_;
  CameraDescription camera_;
  std::unique_ptr<ImageScanBuilder> builder_;
  std::vector<std::vector<uint8_t>> buffers_;
};

// The image path's command-line options, shared by replay and suite.
struct ImagePathFlags {
  std::string from = "auto";   // auto | frames | scans
  std::string model;           // classifier; default by session kind
  std::string camera;          // camera.yaml override
  std::string stereo_options;  // YAML with a `stereo:` section

  void add_to(CLI::App& cmd);
};

// The image path's per-scan figures, summed while replaying.
struct ImagePathStats {
  std::vector<double> wall;  // seconds per scan, frames -> OmniScan
  ScanStageTimes stages;
  size_t points = 0;

  // One line: scans, median wall ms, points per scan, stage CPU ms per scan; "" when no scan was built.
  std::string summary() const;
};

// A scan loader for replay_session: through the image path when the flags and the session say so (then
// `holder` keeps the source alive and `stats` collects timings), else empty (the PLYs are read).
// The classifier defaults to config/classifier/camvid.yaml, or for rendered sessions (they carry the
// simulator's world.yaml) to config/classifier/sim.yaml when that model exists.
Result<ScanLoader> make_scan_loader(const ImagePathFlags& flags, bool no_classifier, const Session& session,
                                    std::unique_ptr<FrameScanSource>& holder, ImagePathStats& stats);

}  // namespace lineloc::tools

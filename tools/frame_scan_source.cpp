#include "tools/frame_scan_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/camera/raw_frame_file.hpp"
#include "core/stereo/stereo_options_yaml.hpp"
#include "tools/default_paths.hpp"

namespace lineloc::tools {
namespace {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Reads a whole file into `out` (reused), without the allocation of a fresh vector per frame.
Status read_into(const std::filesystem::path& path, std::vector<uint8_t>& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  in.seekg(0, std::ios::end);
  const auto size = static_cast<size_t>(in.tellg());
  in.seekg(0);
  out.resize(size);
  if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size))) {
    return Error{path.string() + ": read failed"};
  }
  return ok_status();
}

}  // namespace

Result<std::unique_ptr<FrameScanSource>> FrameScanSource::open(const Session& session,
                                                               const FrameScanOptions& options) {
  std::unique_ptr<FrameScanSource> src(new FrameScanSource());
  if (session.frames.empty()) return Error{session.dir.string() + ": the session has no frames.txt"};
  const std::filesystem::path camera_path =
      !options.camera.empty() ? options.camera : session.camera_yaml.value_or(session.dir / "camera.yaml");
  auto camera = read_camera_description(camera_path);
  if (!camera.ok()) return camera.error();
  src->camera_ = *camera;

  src->by_scan_.assign(session.scans.size(), {});
  for (const FrameEntry& f : session.frames) {
    if (f.scan < 0 || f.scan >= static_cast<int>(session.scans.size())) {
      return Error{(session.dir / "frames.txt").string() + ": frame " + f.image.string() + " names scan " +
                   std::to_string(f.scan) + " but scans.txt has " + std::to_string(session.scans.size())};
    }
    src->by_scan_[f.scan].push_back(f);
  }
  for (auto& views : src->by_scan_) {
    std::sort(views.begin(), views.end(),
              [](const FrameEntry& a, const FrameEntry& b) { return a.view < b.view; });
    for (size_t i = 1; i < views.size(); ++i) {
      if (views[i].view == views[i - 1].view) {
        return Error{(session.dir / "frames.txt").string() + ": scan " + std::to_string(views[i].scan) +
                     " lists view " + std::to_string(views[i].view) + " twice"};
      }
    }
  }

  ImageScanOptions scan_options;
  if (!options.stereo_yaml.empty()) {
    auto stereo = load_stereo_options(options.stereo_yaml);
    if (!stereo.ok()) return stereo.error();
    scan_options.stereo = *stereo;
  }
  std::shared_ptr<const BuildingClassifier> classifier;
  if (options.use_classifier) {
    auto model = BuildingClassifier::load(options.model);
    if (!model.ok()) return model.error();
    classifier = std::make_shared<const BuildingClassifier>(std::move(*model));
  }
  auto builder = ImageScanBuilder::create(src->camera_, scan_options, std::move(classifier));
  if (!builder.ok()) return Error{camera_path.string() + ": " + builder.error().message};
  src->builder_ = std::move(*builder);
  return src;
}

bool FrameScanSource::has_frames(int scan) const {
  return scan >= 0 && scan < static_cast<int>(by_scan_.size()) && !by_scan_[scan].empty();
}

int FrameScanSource::views_of(int scan) const {
  return has_frames(scan) ? static_cast<int>(by_scan_[scan].size()) : 0;
}

const std::vector<FrameEntry>& FrameScanSource::frames_of(int scan) const {
  static const std::vector<FrameEntry> none;
  return has_frames(scan) ? by_scan_[scan] : none;
}

Result<std::vector<RawView>> FrameScanSource::read_views(int scan) {
  if (!has_frames(scan)) return Error{"scan " + std::to_string(scan) + " has no frames in frames.txt"};
  const auto& entries = by_scan_[scan];
  if (buffers_.size() < entries.size()) buffers_.resize(entries.size());
  std::vector<RawView> views(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    const FrameEntry& f = entries[i];
    if (Status s = read_into(f.image, buffers_[i]); !s.ok()) return s.error();
    auto header = parse_raw_frame_header(
        std::span<const uint8_t>(buffers_[i]).first(std::min(buffers_[i].size(), kMaxRawFrameHeaderBytes)));
    if (!header.ok()) return Error{f.image.string() + ": " + header.error().message};
    auto map = sensor_map_for(camera_, header->coding);
    if (!map.ok()) return Error{f.image.string() + ": " + map.error().message};
    RawView& v = views[i];
    v.layout = RawFrameLayout{header->coding, header->width, header->height, *map};
    v.bytes = std::span<const uint8_t>(buffers_[i]).subspan(header->header_bytes);
    if (Status s = validate_frame_size(v.layout, v.bytes.size()); !s.ok()) {
      return Error{f.image.string() + ": " + s.error().message};
    }
    v.pan = f.pan_deg * M_PI / 180.0;
    v.tilt = f.tilt_deg * M_PI / 180.0;
  }
  return views;
}

Result<OmniScan> FrameScanSource::build(int scan, double t, ScanStageTimes* times) {
  auto views = read_views(scan);
  if (!views.ok()) return views.error();
  static const OpenCvExecutor per_view(1);  // one view per task: six views keep two cores busy
  auto built = builder_->build(*views, t, per_view, monotonic_seconds, times);
  if (!built.ok()) return Error{"scan " + std::to_string(scan) + ": " + built.error().message};
  return built;
}

Result<std::vector<cv::Mat>> FrameScanSource::rectified_left_views(int scan) {
  auto views = read_views(scan);
  if (!views.ok()) return views.error();
  std::vector<cv::Mat> out(views->size());
  for (size_t i = 0; i < views->size(); ++i) {
    if (Status s = builder_->rectified_left_view((*views)[i], out[i]); !s.ok()) {
      return Error{by_scan_[scan][i].image.string() + ": " + s.error().message};
    }
  }
  return out;
}

void ImagePathFlags::add_to(CLI::App& cmd) {
  cmd.add_option("--from", from,
                 "where scans come from: frames (the image path: decode, stereo, classifier), scans (the "
                 "PLYs), auto (frames when the session has them)")
      ->check(CLI::IsMember({"auto", "frames", "scans"}))
      ->capture_default_str();
  cmd.add_option("--model", model,
                 "building classifier for the image path (default: config/classifier/camvid.yaml; for "
                 "simulated sessions config/classifier/sim.yaml when it exists)");
  cmd.add_option("--camera", camera, "camera description for the image path (default: the session's)");
  cmd.add_option("--stereo-options", stereo_options, "YAML with a `stereo:` section (image path)");
}

std::string ImagePathStats::summary() const {
  if (wall.empty()) return "";
  std::vector<double> w = wall;
  std::sort(w.begin(), w.end());
  const double n = static_cast<double>(w.size());
  char line[320];
  std::snprintf(
      line, sizeof(line),
      "image path: %zu scans from frames, median %.0f ms wall per scan, %.0f points per scan; stage "
      "CPU per scan: decode %.0f, rectify %.0f, disparity %.0f, classify %.0f, reproject %.0f ms",
      w.size(), 1000 * w[w.size() / 2], static_cast<double>(points) / n, 1000 * stages.decode / n,
      1000 * stages.rectify / n, 1000 * stages.disparity / n, 1000 * stages.classify / n,
      1000 * stages.reproject / n);
  return line;
}

Result<ScanLoader> make_scan_loader(const ImagePathFlags& flags, bool no_classifier, const Session& session,
                                    std::unique_ptr<FrameScanSource>& holder, ImagePathStats& stats) {
  if (flags.from == "scans") return ScanLoader{};
  if (session.frames.empty()) {
    if (flags.from == "frames")
      return Error{session.dir.string() + ": --from frames, but there is no frames.txt"};
    return ScanLoader{};
  }
  FrameScanOptions fo;
  fo.camera = flags.camera;
  fo.use_classifier = !no_classifier;
  if (!flags.model.empty()) {
    fo.model = flags.model;
  } else if (std::filesystem::exists(session.dir / "world.yaml") &&
             std::filesystem::exists(default_sim_classifier_path())) {
    // A model trained on rendered images suits rendered sessions (they carry the simulator's world.yaml).
    fo.model = default_sim_classifier_path();
  } else {
    fo.model = default_classifier_path();
  }
  fo.stereo_yaml = flags.stereo_options;
  auto opened = FrameScanSource::open(session, fo);
  if (!opened.ok()) return opened.error();
  holder = std::move(*opened);
  FrameScanSource* source = holder.get();
  return ScanLoader([source, &stats](int index, const ScanEntry& entry) -> Result<OmniScan> {
    const double t0 = monotonic_seconds();
    ScanStageTimes times;
    auto scan = source->build(index, entry.t, &times);
    if (!scan.ok()) return scan;
    stats.wall.push_back(monotonic_seconds() - t0);
    stats.stages += times;
    stats.points += scan->points.size();
    return scan;
  });
}

}  // namespace lineloc::tools

#include "sim/session/frame_output.hpp"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "core/camera/raw_frame_file.hpp"
#include "sim/common/random_streams.hpp"

namespace lineloc::sim {
namespace fs = std::filesystem;
namespace {

Status write_png(const fs::path& path, const cv::Mat& image) {
  try {
    if (cv::imwrite(path.string(), image)) return ok_status();
  } catch (const cv::Exception& e) {
    return Error{path.string() + ": cannot write PNG: " + e.what()};
  }
  return Error{path.string() + ": cannot write PNG"};
}

}  // namespace

Result<FrameOutput> FrameOutput::create(const SimulatedSession& session, const fs::path& dir) {
  const FrameOptions& o = session.options.frames;
  if (!o.camera) return Error{"sim: frames need a camera description"};
  auto renderer =
      WorldRenderer::create(session.world, *o.camera, o.render, session.options.seed, o.camera_source);
  if (!renderer) return renderer.error();
  std::error_code ec;
  for (const char* sub : {"frames", "labels", "images"}) {
    if ((std::string(sub) == "labels" && !o.labels) || (std::string(sub) == "images" && !o.debug_images))
      continue;
    fs::create_directories(dir / sub, ec);
    if (ec) return Error{(dir / sub).string() + ": cannot create folder: " + ec.message()};
  }
  return FrameOutput(session, fs::absolute(dir), std::move(*renderer));
}

Status FrameOutput::write_scan(std::size_t scan) {
  const SimOptions& o = session_->options;
  const ScanStop& stop = session_->run.scans.at(scan);
  const std::vector<double>& pans = o.scan.pans_deg;
  // The scan is stamped mid-way through its standing time; the views spread evenly over it.
  const double step = o.drive.stand_time / static_cast<double>(pans.size());
  const double t0 = stop.t - 0.5 * o.drive.stand_time;
  Rng encoder = make_stream(o.seed, "frames/encoder", scan);
  const RawFrameLayout layout = renderer_->layout();
  for (std::size_t v = 0; v < pans.size(); ++v) {
    ViewRequest request;
    request.pose = stop.true_pose;
    request.pan = deg2rad(pans[v]);
    request.tilt = deg2rad(o.scan.tilt_deg);
    request.scan = scan;
    request.view = static_cast<int>(v);
    request.labels = o.frames.labels;
    request.clean_image = o.frames.debug_images;
    const RenderedView view = renderer_->render(request);

    char stem[48];
    std::snprintf(stem, sizeof stem, "%04zu_%zu", scan, v);
    const fs::path frame = dir_ / "frames" / (std::string(stem) + ".ppm");
    if (Status s = write_raw_frame_file(frame, layout.coding, layout.width, layout.height, view.raw); !s)
      return s;
    if (o.frames.labels) {
      if (Status s = write_png(dir_ / "labels" / (std::string(stem) + ".png"), view.labels); !s) return s;
    }
    if (o.frames.debug_images) {
      if (Status s = write_png(dir_ / "images" / (std::string(stem) + ".png"), view.clean); !s) return s;
    }
    FrameEntry entry;
    entry.t = t0 + (static_cast<double>(v) + 0.5) * step;
    entry.scan = static_cast<int>(scan);
    entry.view = static_cast<int>(v);
    entry.pan_deg = pans[v] + gaussian(encoder, o.frames.encoder_sigma_deg);
    entry.tilt_deg = o.scan.tilt_deg + gaussian(encoder, o.frames.encoder_sigma_deg);
    entry.image = frame;
    frames_.push_back(entry);
  }
  return ok_status();
}

Status FrameOutput::finish() const {
  if (Status s = write_frame_index(dir_, frames_); !s) return s;
  return write_camera_description(dir_ / "camera.yaml", *session_->options.frames.camera);
}

}  // namespace lineloc::sim

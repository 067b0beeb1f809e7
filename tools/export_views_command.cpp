// `lineloc export-views SESSION... --out DIR`: training pairs for the building classifier from rendered
// sessions (`lineloc sim --frames --labels`). The image path classifies the RECTIFIED left view at the
// matcher's resolution, not the camera's full frame, so a classifier for it must learn from that view: each
// raw frame goes through the image path's own decode, debayer and rectification (FrameScanSource ->
// ImageScanBuilder), and its label image through the same geometry (nearest neighbour). The pairs are named
// alike in DIR/images and DIR/labels, as `lineloc train-classifier --images --labels` pairs them.
#include <iostream>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/session/session.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"
#include "tools/frame_scan_source.hpp"
#include "tools/progress_bar.hpp"
#include "tools/stereo_image_io.hpp"

namespace lineloc::tools {
namespace {

namespace fs = std::filesystem;

struct ExportViewsArgs {
  std::vector<std::string> sessions;
  std::string out;
  std::string camera;
  std::string stereo_options;
  int outside_class = 11;  // CamVid "void", which train-classifier --ignore-class 11 skips
  bool force = false;
};

// One frame to export: where its label image is and the name its pair gets.
struct ExportItem {
  int scan = 0;
  int index = 0;  // in the scan's view order
  fs::path labels;
  std::string name;  // <session folder>_<frame stem>.png
};

struct OpenSession {
  Session session;
  std::unique_ptr<FrameScanSource> source;
  std::vector<ExportItem> items;
};

// Loads a session and checks, before anything is written, that every frame has its label image.
Result<OpenSession> open_session(const std::string& dir, const ExportViewsArgs& args) {
  auto session = load_session(dir);
  if (!session) return session.error();
  if (session->frames.empty()) {
    return Error{dir + ": the session has no frames.txt (render it with `lineloc sim --frames --labels`)"};
  }
  FrameScanOptions fo;
  fo.camera = args.camera;
  fo.use_classifier = false;
  fo.stereo_yaml = args.stereo_options;
  auto source = FrameScanSource::open(*session, fo);
  if (!source) return source.error();
  OpenSession s{std::move(*session), std::move(*source), {}};
  const std::string prefix = fs::path(dir).lexically_normal().filename().string();
  for (int scan = 0; scan < static_cast<int>(s.session.scans.size()); ++scan) {
    const std::vector<FrameEntry>& frames = s.source->frames_of(scan);
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
      const std::string stem = frames[i].image.stem().string();
      ExportItem item{scan, i, s.session.dir / "labels" / (stem + ".png"), prefix + "_" + stem + ".png"};
      std::error_code ec;
      if (!fs::is_regular_file(item.labels, ec)) {
        return Error{item.labels.string() + ": no label image for frame " + frames[i].image.string() +
                     " (render the session with `lineloc sim --frames --labels`)"};
      }
      s.items.push_back(std::move(item));
    }
  }
  return s;
}

Result<cv::Mat> read_labels(const fs::path& path) {
  cv::Mat labels = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (labels.empty()) return Error{path.string() + ": cannot read the label image"};
  if (labels.type() != CV_8UC1) {
    return Error{path.string() + ": the label image is not 8-bit single-channel (class index per pixel)"};
  }
  return labels;
}

// Writes every pair of `sessions` into `dir` (images/ and labels/).
int write_views(std::vector<OpenSession>& sessions, const ExportViewsArgs& args, const fs::path& dir,
                size_t total) {
  std::error_code ec;
  for (const char* sub : {"images", "labels"}) {
    fs::create_directories(dir / sub, ec);
    if (ec) return fail("lineloc", kRuntimeFailure, (dir / sub).string() + ": " + ec.message());
  }
  ProgressBar bar("lineloc export-views");
  size_t done = 0;
  for (OpenSession& s : sessions) {
    for (size_t k = 0; k < s.items.size();) {
      const int scan = s.items[k].scan;
      auto views = s.source->rectified_left_views(scan);
      if (!views) return fail("lineloc", kRuntimeFailure, views.error().message);
      for (; k < s.items.size() && s.items[k].scan == scan; ++k) {
        const ExportItem& item = s.items[k];
        auto labels = read_labels(item.labels);
        if (!labels) return fail("lineloc", kBadInput, labels.error().message);
        cv::Mat rectified_labels;
        if (Status st = s.source->builder().rectifier().rectify_left_labels(
                *labels, static_cast<uint8_t>(args.outside_class), rectified_labels);
            !st)
          return fail("lineloc", kBadInput, item.labels.string() + ": " + st.error().message);
        if (Status st = write_png(dir / "images" / item.name, (*views)[item.index]); !st)
          return fail("lineloc", kRuntimeFailure, st.error().message);
        if (Status st = write_png(dir / "labels" / item.name, rectified_labels); !st)
          return fail("lineloc", kRuntimeFailure, st.error().message);
        bar.update(static_cast<int>(++done), static_cast<int>(total));
      }
    }
  }
  bar.finish();
  return kOk;
}

int run_export(const ExportViewsArgs& args) {
  std::error_code ec;
  const fs::path out = fs::path(args.out).lexically_normal();
  if (fs::exists(out, ec) && (!fs::is_directory(out, ec) || (!fs::is_empty(out, ec) && !args.force))) {
    return fail("lineloc", kBadInput,
                args.out + ": exists and is not an empty folder (use --force to replace it)");
  }
  std::vector<OpenSession> sessions;
  std::map<std::string, std::string> named;  // output prefix -> session, so two folders never collide
  size_t total = 0;
  for (const std::string& dir : args.sessions) {
    auto s = open_session(dir, args);
    if (!s) return fail("lineloc", kBadInput, s.error().message);
    const std::string prefix = fs::path(dir).lexically_normal().filename().string();
    if (auto [it, fresh] = named.emplace(prefix, dir); !fresh) {
      return fail("lineloc", kBadInput,
                  dir + " and " + it->second + " share the folder name '" + prefix +
                      "': their exported views would overwrite each other");
    }
    total += s->items.size();
    sessions.push_back(std::move(*s));
  }
  // Whole or nothing: everything goes into a staging folder beside OUT, renamed into place at the end.
  const fs::path staging = out.parent_path() / (out.filename().string() + ".partial");
  fs::remove_all(staging, ec);
  if (const int code = write_views(sessions, args, staging, total); code != kOk) {
    fs::remove_all(staging, ec);
    return code;
  }
  fs::remove_all(out, ec);
  if (!ec) fs::rename(staging, out, ec);
  if (ec) {
    fs::remove_all(staging, ec);
    return fail("lineloc", kRuntimeFailure,
                args.out + ": cannot move the exported views into place: " + ec.message());
  }
  const cv::Size size = sessions.front().source->builder().rectifier().geometry().size;
  std::cout << "wrote " << total << " rectified left views (" << size.width << "x" << size.height
            << ") and their labels from " << sessions.size() << " session(s) to " << args.out
            << "/images and " << args.out << "/labels\n";
  return kOk;
}

}  // namespace

void register_export_views_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ExportViewsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export-views",
      "Classifier training pairs from rendered sessions (lineloc sim --frames --labels): every raw frame's "
      "rectified left view, as the image path's classifier sees it (decode, debayer, downscale, rectify), "
      "and its label image carried through the same geometry (nearest neighbour), written as "
      "OUT/images/<session>_<frame>.png and OUT/labels/<session>_<frame>.png for `lineloc "
      "train-classifier`.");
  cmd->add_option("sessions", args->sessions, "session folders with frames.txt and labels/")->required();
  cmd->add_option("--out,-o", args->out,
                  "folder to write images/ and labels/ into (must not exist or be "
                  "empty)")
      ->required();
  cmd->add_option("--camera", args->camera, "camera description (default: each session's camera.yaml)");
  cmd->add_option("--stereo-options", args->stereo_options,
                  "YAML with a `stereo:` section, as given to replay (its scale sets the view size)");
  cmd->add_option("--outside-class", args->outside_class,
                  "label of rectified pixels that come from outside the frame (11 = CamVid void)")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  cmd->add_flag("--force", args->force, "replace a non-empty OUT folder");
  cmd->callback([args, &ctx] { ctx.exit_code = run_export(*args); });
}

}  // namespace lineloc::tools

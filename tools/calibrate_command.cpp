// `lineloc calibrate`: chessboard stereo calibration from two globs of images (camera 1 = the left images).
// Detects the board pair by pair with progress, calibrates (core/calib), prints the RMS reprojection error,
// the baseline, every view's errors and the views it rejected and why, and writes the calibration part of
// camera.yaml (DESIGN.md §5) atomically. `--show-corners DIR` writes one picture per pair to judge by eye.
#include <glob.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/calib/image_pairing.hpp"
#include "core/calib/stereo_calibration.hpp"
#include "core/common/size_text.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"
#include "tools/progress_bar.hpp"
#include "tools/text_format.hpp"

namespace lineloc::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct CalibrateArgs {
  std::string left_glob, right_glob, board = "9x6", out, pair = "wide", show_corners, finder = "sb";
  double square = 0;
  bool fix_intrinsics = false;
  double outlier_factor = calib::CalibrationOptions{}.outlier_factor;
};

// The regular files a glob pattern matches, sorted; an error names the option and the pattern.
Result<std::vector<fs::path>> expand(const std::string& option, const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<fs::path> files;
  for (std::size_t i = 0; rc == 0 && i < g.gl_pathc; ++i) {
    std::error_code ec;
    if (fs::is_regular_file(g.gl_pathv[i], ec)) files.emplace_back(g.gl_pathv[i]);
  }
  globfree(&g);
  if (rc != 0 && rc != GLOB_NOMATCH) return Error{option + " '" + pattern + "': cannot expand the pattern"};
  if (files.empty()) return Error{option + " '" + pattern + "': no files match"};
  return files;
}

Result<cv::Mat> read_board_image(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Error{path.string() + ": no such file"};
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return Error{path.string() + ": cannot read as an image (" + e.err + ")"};
  }
  if (image.empty()) return Error{path.string() + ": cannot read as an image (unknown format or corrupt)"};
  return image;
}

std::string pair_name(const calib::ImagePair& p) {
  return p.left.filename().string() + " + " + p.right.filename().string();
}

Result<calib::CalibrationOptions> options_from(const CalibrateArgs& args) {
  calib::CalibrationOptions o;
  Result<cv::Size> board = calib::parse_board_size(args.board);
  if (!board) return Error{"--" + board.error().message};
  o.board_size = *board;
  if (!(args.square > 0))
    return Error{"--square " + fixed(args.square, 4) + ": must be a positive length in metres"};
  o.square_size = args.square;
  if (args.finder == "classic")
    o.corner_finder = calib::CornerFinder::kClassic;
  else if (args.finder != "sb")
    return Error{"--finder '" + args.finder + "': expected classic or sb"};
  o.refine_intrinsics = !args.fix_intrinsics;
  o.outlier_factor = args.outlier_factor;
  if (Status s = calib::check_calibration_options(o); !s) return s.error();
  return o;
}

// Detects the board in every pair; the first pair's left image fixes the calibration's image size.
struct Detected {
  std::vector<calib::PairDetection> detections;
  cv::Size image_size;
};

Result<Detected> detect_all(const std::vector<calib::ImagePair>& pairs, const calib::CalibrationOptions& o) {
  Detected d;
  ProgressBar bar("lineloc calibrate: corners");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    bar.update(static_cast<int>(i), static_cast<int>(pairs.size()), pairs[i].left.filename().string());
    Result<cv::Mat> left = read_board_image(pairs[i].left);
    if (!left) return left.error();
    Result<cv::Mat> right = read_board_image(pairs[i].right);
    if (!right) return right.error();
    if (left->size() != right->size()) {
      return Error{pairs[i].left.string() + " is " + size_text(left->size()) + " but " +
                   pairs[i].right.string() + " is " + size_text(right->size()) +
                   ": left/right size mismatch"};
    }
    if (i == 0) d.image_size = left->size();
    d.detections.push_back(calib::detect_pair(pair_name(pairs[i]), *left, *right, d.image_size, o));
  }
  bar.update(static_cast<int>(pairs.size()), static_cast<int>(pairs.size()));
  bar.finish();
  return d;
}

void print_calibration_report(const calib::StereoCalibration& c,
                              const std::vector<calib::PairDetection>& detections,
                              const calib::CalibrationOptions& o) {
  const CameraDescription& cam = c.camera;
  std::cout << "RMS reprojection error: " << fixed(c.rms, 4) << " px over " << c.used_views << " views ("
            << (o.refine_intrinsics ? "intrinsics refined jointly" : "intrinsics fixed") << "; "
            << (o.refine_intrinsics ? "fixed" : "refined") << " would give " << fixed(c.alternative_rms, 4)
            << " px; each camera alone: left " << fixed(c.left_rms, 4) << ", right " << fixed(c.right_rms, 4)
            << ")\n";
  std::cout << "baseline: " << fixed(cam.baseline(), 5) << " m (square " << o.square_size
            << " m; the baseline scales with it), T = [" << fixed(cam.T[0], 5) << ", " << fixed(cam.T[1], 5)
            << ", " << fixed(cam.T[2], 5) << "]\n";
  for (int k = 0; k < 2; ++k) {
    const cv::Matx33d& K = k == 0 ? cam.K1 : cam.K2;
    std::cout << (k == 0 ? "left:  " : "right: ") << "fx " << fixed(K(0, 0), 2) << " fy " << fixed(K(1, 1), 2)
              << " cx " << fixed(K(0, 2), 2) << " cy " << fixed(K(1, 2), 2) << "\n";
  }
  std::cout << "per-view errors (px):\n  left    right   rms     view\n";
  for (const calib::ViewReport& v : c.views) {
    std::cout << "  " << fixed(v.left_px, 4) << "  " << fixed(v.right_px, 4) << "  " << fixed(v.rms_px, 4)
              << "  " << v.name << (v.used ? "" : "  (rejected)") << "\n";
  }
  int rejected = 0;
  for (const calib::PairDetection& d : detections) rejected += d.view ? 0 : 1;
  for (const calib::ViewReport& v : c.views) rejected += v.used ? 0 : 1;
  std::cout << "rejected views: " << rejected << "\n";
  for (const calib::PairDetection& d : detections)
    if (!d.view) std::cout << "  " << d.name << ": " << d.rejection << "\n";
  for (const calib::ViewReport& v : c.views)
    if (!v.used) std::cout << "  " << v.name << ": " << v.rejection << "\n";
}

// One picture per pair, named after the left image: corners as found, caption with the outcome.
Status write_pictures(const fs::path& dir, const std::vector<calib::ImagePair>& pairs,
                      const std::vector<calib::PairDetection>& detections, const calib::StereoCalibration* c,
                      const calib::CalibrationOptions& o) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create the folder (" + ec.message() + ")"};
  std::size_t view = 0;  // index into c->views, which holds the detected pairs in order
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const calib::PairDetection& d = detections[i];
    std::string caption = d.name + ": ";
    if (!d.view) {
      caption += "rejected, " + d.rejection;
    } else if (c) {
      const calib::ViewReport& v = c->views[view++];
      caption += (v.used ? "used, " : "rejected, ") + fixed(v.rms_px, 3) + " px";
    } else {
      caption += "corners found";
    }
    Result<cv::Mat> left = read_board_image(pairs[i].left), right = read_board_image(pairs[i].right);
    if (!left) return left.error();
    if (!right) return right.error();
    const fs::path out = dir / (pairs[i].left.stem().string() + "_corners.png");
    bool written = false;
    try {
      written = cv::imwrite(out.string(), calib::draw_pair_corners(*left, *right, d, o.board_size, caption));
    } catch (const cv::Exception& e) {
      return Error{out.string() + ": cannot write (" + e.err + ")"};
    }
    if (!written) return Error{out.string() + ": cannot write"};
  }
  return ok_status();
}

int run_calibrate(const CalibrateArgs& args) {
  const auto started = Clock::now();
  Result<calib::CalibrationOptions> options = options_from(args);
  if (!options) return fail("lineloc calibrate", kBadInput, options.error().message);
  const calib::CalibrationOptions& o = *options;
  if (o.board_size.width % 2 == o.board_size.height % 2) {
    std::cerr
        << "lineloc calibrate: warning: a " << args.board
        << " board looks the same turned by 180 degrees; left and right may disagree on its corner order\n";
  }
  const std::optional<StereoPair> pair = parse_stereo_pair(args.pair);
  if (!pair)
    return fail("lineloc calibrate", kBadInput, "--pair '" + args.pair + "': expected wide or narrow");
  Result<std::vector<fs::path>> left = expand("--left", args.left_glob);
  if (!left) return fail("lineloc calibrate", kBadInput, left.error().message);
  Result<std::vector<fs::path>> right = expand("--right", args.right_glob);
  if (!right) return fail("lineloc calibrate", kBadInput, right.error().message);
  Result<calib::ImagePairing> pairing = calib::pair_images(*left, *right);
  if (!pairing)
    return fail(
        "lineloc calibrate", kBadInput,
        "--left '" + args.left_glob + "', --right '" + args.right_glob + "': " + pairing.error().message);
  std::cout << "pairs: " << pairing->pairs.size() << ", matched " << to_string(pairing->method) << "\n";

  Result<Detected> detected = detect_all(pairing->pairs, o);
  if (!detected) return fail("lineloc calibrate", kBadInput, detected.error().message);
  std::vector<calib::CalibrationView> views;
  for (const calib::PairDetection& d : detected->detections)
    if (d.view) views.push_back(*d.view);
  const double detect_s = seconds_since(started);
  std::cout << "board " << args.board << " found in both images of " << views.size() << " of "
            << pairing->pairs.size() << " pairs (" << fixed(detect_s, 2) << " s)\n";

  const auto calib_started = Clock::now();
  Result<calib::StereoCalibration> c = calib::calibrate_stereo(views, detected->image_size, o);
  if (!c) {
    std::string why = c.error().message;
    for (const calib::PairDetection& d : detected->detections)
      if (!d.view) why += "\n  " + d.name + ": " + d.rejection;
    if (!args.show_corners.empty())
      (void)write_pictures(args.show_corners, pairing->pairs, detected->detections, nullptr, o);
    return fail("lineloc calibrate", kBadInput, why);
  }
  c->camera.pair = *pair;
  std::cout << "calibrated in " << fixed(seconds_since(calib_started), 2) << " s, " << c->rounds
            << (c->rounds == 1 ? " round" : " rounds") << ", image size " << size_text(detected->image_size)
            << "\n";
  print_calibration_report(*c, detected->detections, o);
  if (!args.show_corners.empty()) {
    if (Status s = write_pictures(args.show_corners, pairing->pairs, detected->detections, &*c, o); !s)
      return fail("lineloc calibrate", kRuntimeFailure, s.error().message);
    std::cout << "corner pictures: " << args.show_corners << "\n";
  }
  if (Status s = write_camera_description(args.out, c->camera); !s)
    return fail("lineloc calibrate", kRuntimeFailure, s.error().message);
  std::cout << "wrote " << args.out << " (" << fixed(seconds_since(started), 2) << " s in all)\n";
  return kOk;
}

}  // namespace

void register_calibrate_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd =
      app.add_subcommand("calibrate", "chessboard stereo calibration -> camera.yaml (calibration part)");
  cmd->add_option("--left", args->left_glob,
                  "glob of the left (camera 1) images, quoted, e.g. 'calib/left*.jpg'")
      ->required();
  cmd->add_option("--right", args->right_glob, "glob of the right images")->required();
  cmd->add_option("--board", args->board, "inner corners WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--square", args->square, "side of one square in metres (T and the baseline scale with it)")
      ->required();
  cmd->add_option("--out", args->out, "the camera description to write (YAML)")->required();
  cmd->add_option("--pair", args->pair, "which XB3 pair the images are from: wide | narrow")
      ->capture_default_str();
  cmd->add_option("--show-corners", args->show_corners, "write a picture of the corners of each pair to DIR");
  cmd->add_option("--finder", args->finder,
                  "sb (findChessboardCornersSB) | classic (findChessboardCorners + cornerSubPix)")
      ->capture_default_str();
  cmd->add_flag("--fix-intrinsics", args->fix_intrinsics,
                "stereoCalibrate keeps each camera's own intrinsics (default: refines them jointly)");
  cmd->add_option("--outlier-factor", args->outlier_factor, "reject views with error > FACTOR x the median")
      ->capture_default_str();
  cmd->callback([args, &ctx] { ctx.exit_code = run_calibrate(*args); });
}

}  // namespace lineloc::tools

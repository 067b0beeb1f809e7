// `lineloc disparity LEFT RIGHT --out D.pfm`: the disparity of one stereo pair with lineloc's matcher, as a
// PFM in pixels of the left view (invalid = inf), for inspection and evaluation. The images are taken as
// rectified unless --calib gives the calibration to rectify them with first.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "core/camera/camera_description.hpp"
#include "core/stereo/disparity_matcher.hpp"
#include "core/stereo/pfm.hpp"
#include "core/stereo/stereo_options_yaml.hpp"
#include "core/stereo/stereo_rectifier.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"
#include "tools/stereo_image_io.hpp"

namespace lineloc::tools {
namespace {

struct DisparityArgs {
  std::string left, right, out, calib, options, png;
  bool filled = false;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int run_disparity(const DisparityArgs& args) {
  StereoOptions options;
  if (!args.options.empty()) {
    auto loaded = load_stereo_options(args.options);
    if (!loaded) return fail("lineloc disparity", kBadInput, loaded.error().message);
    options = *loaded;
  }
  auto left = read_image(args.left);
  if (!left) return fail("lineloc disparity", kBadInput, left.error().message);
  auto right = read_image(args.right);
  if (!right) return fail("lineloc disparity", kBadInput, right.error().message);
  if (Status s = check_pair(args.left, *left, args.right, *right); !s)
    return fail("lineloc disparity", kBadInput, s.error().message);

  cv::Mat rect_left = *left, rect_right = *right;
  double rectify_ms = 0;
  if (!args.calib.empty()) {
    auto camera = read_camera_description(args.calib);
    if (!camera) return fail("lineloc disparity", kBadInput, camera.error().message);
    // The images are either the calibrated size or half of it (the pipeline's views).
    const cv::Size full = camera->image_size;
    double scale = 0;
    if (left->size() == full) scale = 1.0;
    if (left->cols * 2 == full.width && left->rows * 2 == full.height) scale = 0.5;
    if (scale == 0) {
      return fail("lineloc disparity", kBadInput,
                  args.left + " is " + std::to_string(left->cols) + "x" + std::to_string(left->rows) +
                      " but " + args.calib + " is calibrated for " + std::to_string(full.width) + "x" +
                      std::to_string(full.height) + " (the images must be that size or half of it)");
    }
    auto rectifier = StereoRectifier::create(*camera, scale);
    if (!rectifier)
      return fail("lineloc disparity", kBadInput, args.calib + ": " + rectifier.error().message);
    const auto t0 = std::chrono::steady_clock::now();
    rect_left = cv::Mat();
    rect_right = cv::Mat();
    if (Status s = rectifier->rectify(*left, *right, rect_left, rect_right); !s) {
      return fail("lineloc disparity", kBadInput, s.error().message);
    }
    rectify_ms = ms_since(t0);
  }
  auto matcher = DisparityMatcher::create(options.disparity);
  if (!matcher) return fail("lineloc disparity", kBadInput, matcher.error().message);
  cv::Mat measured, filled;
  const auto t0 = std::chrono::steady_clock::now();
  if (Status s = matcher->compute(rect_left, rect_right, measured, args.filled ? &filled : nullptr); !s) {
    return fail("lineloc disparity", kBadInput, args.left + ": " + s.error().message);
  }
  const double match_ms = ms_since(t0);
  const cv::Mat& result = args.filled ? filled : measured;
  if (Status s = write_pfm(args.out, result); !s)
    return fail("lineloc disparity", kRuntimeFailure, s.error().message);
  if (!args.png.empty()) {
    if (Status s = write_png(args.png, disparity_picture(result)); !s) {
      return fail("lineloc disparity", kRuntimeFailure, s.error().message);
    }
  }
  std::printf("%dx%d, %d disparities: measured density %.1f%%%s; rectify %.1f ms, match %.1f ms -> %s\n",
              result.cols, result.rows, options.disparity.num_disparities,
              100.0 * disparity_density(measured), args.filled ? " (written: filled)" : "", rectify_ms,
              match_ms, args.out.c_str());
  return 0;
}

}  // namespace

void register_disparity_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<DisparityArgs>();
  CLI::App* cmd = app.add_subcommand("disparity",
                                     "Disparity of a stereo pair with lineloc's matcher (OpenCV SGBM, the "
                                     "stereo options), written as PFM in "
                                     "pixels of the left view, invalid = inf. LEFT and RIGHT are taken as "
                                     "rectified unless --calib is given.");
  cmd->add_option("LEFT", args->left, "left image (camera 1)")->required();
  cmd->add_option("RIGHT", args->right, "right image (camera 2)")->required();
  cmd->add_option("--out", args->out, "output disparity, PFM (Middlebury float format)")->required();
  cmd->add_option(
      "--calib", args->calib,
      "camera.yaml (DESIGN.md §5): rectify first; the images must be its image_size or half of it");
  cmd->add_option("--options", args->options, "YAML with a `stereo:` section (matcher parameters)");
  cmd->add_flag("--filled", args->filled,
                "write the filled disparity (holes guessed from the background) instead of the measured one");
  cmd->add_option("--png", args->png, "also write a colour-mapped picture (invalid = black)");
  cmd->callback([args, &ctx] { ctx.exit_code = run_disparity(*args); });
}

}  // namespace lineloc::tools

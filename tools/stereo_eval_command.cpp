// `lineloc stereo-eval`: issue 3's acceptance point 1 on a Middlebury pair. In one process and interleaved
// run by run (so both see the same machine load), it times and scores
//  (a) the baseline: plain StereoSGBM MODE_SGBM_3WAY with the parameters of OpenCV's samples/cpp/
//      stereo_match.cpp (--algorithm=sgbm3way, default block size 3, P1/P2 = 8/32 * channels * 3^2,
//      preFilterCap 63, uniquenessRatio 10, speckleWindowSize 100, speckleRange 32, disp12MaxDiff 1,
//      numDisparities = ((width / 8) + 15) & -16 unless --max-disp), on the images as loaded (colour);
//  (b) lineloc's DisparityMatcher with the stereo options (defaults or --options; --max-disp sets its range).
// Scores follow ximgproc's disparity_filtering sample: its ROI for the baseline matcher (used for both),
// cv::ximgproc::readGT ground truth and computeBadPixelPercent (holes count as bad), plus density and the
// error among valid pixels. Times are medians over --runs of the matcher call alone.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>
#include <string>
#include <vector>

#include "core/stereo/disparity_eval.hpp"
#include "core/stereo/disparity_matcher.hpp"
#include "core/stereo/stereo_options_yaml.hpp"
#include "tools/commands.hpp"
#include "tools/exit_codes.hpp"
#include "tools/stereo_image_io.hpp"

namespace lineloc::tools {
namespace {

constexpr double kBadThreshold = 2.0;  // bad-2.0
constexpr double kAcceptBad = 10.0;    // issue 3, acceptance 1
constexpr double kAcceptRatio = 1.5;

struct StereoEvalArgs {
  std::string left, right, gt, options;
  int runs = 5;
  int max_disp = 0;  // 0: the stereo_match.cpp rule
  bool json = false;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

cv::Ptr<cv::StereoSGBM> baseline_matcher(int num_disparities, int channels) {
  const int block = 3;
  return cv::StereoSGBM::create(0, num_disparities, block, 8 * channels * block * block,
                                32 * channels * block * block, 1, 63, 10, 100, 32,
                                cv::StereoSGBM::MODE_SGBM_3WAY);
}

nlohmann::json score_json(const DisparityScore& s) {
  return {{"bad_2_percent", s.bad_percent},
          {"density", s.density},
          {"valid_mean_abs_px", s.valid_mean_abs},
          {"valid_bad_2_percent", s.valid_bad_percent}};
}

void print_row(const char* name, const DisparityScore& s, double ms) {
  std::printf("%-26s %9.2f %8.1f%% %10.3f %11.2f %10.1f\n", name, s.bad_percent, 100.0 * s.density,
              s.valid_mean_abs, s.valid_bad_percent, ms);
}

int run_stereo_eval(const StereoEvalArgs& args) {
  StereoOptions options;
  if (!args.options.empty()) {
    auto loaded = load_stereo_options(args.options);
    if (!loaded) return fail("lineloc stereo-eval", kBadInput, loaded.error().message);
    options = *loaded;
  }
  auto left = read_image(args.left);
  if (!left) return fail("lineloc stereo-eval", kBadInput, left.error().message);
  auto right = read_image(args.right);
  if (!right) return fail("lineloc stereo-eval", kBadInput, right.error().message);
  if (Status s = check_pair(args.left, *left, args.right, *right); !s)
    return fail("lineloc stereo-eval", kBadInput, s.error().message);
  cv::Mat gt;
  if (!std::filesystem::is_regular_file(args.gt))
    return fail("lineloc stereo-eval", kBadInput, args.gt + ": no such file");
  if (cv::ximgproc::readGT(args.gt, gt) != 0) {
    return fail("lineloc stereo-eval", kBadInput,
                args.gt + ": not a ground-truth disparity (8-bit grey Middlebury or MPI-Sintel)");
  }
  if (gt.size() != left->size())
    return fail("lineloc stereo-eval", kBadInput, args.gt + ": ground truth is not the size of the images");
  const int num_disp = args.max_disp > 0 ? (args.max_disp + 15) / 16 * 16 : ((left->cols / 8) + 15) & -16;
  options.disparity.num_disparities = num_disp;
  auto matcher = DisparityMatcher::create(options.disparity);
  if (!matcher) return fail("lineloc stereo-eval", kBadInput, matcher.error().message);
  auto baseline = baseline_matcher(num_disp, left->channels());
  const cv::Rect roi = matcher_roi(left->size(), 0, num_disp, baseline->getBlockSize());
  if (roi.width <= 0 || roi.height <= 0)
    return fail("lineloc stereo-eval", kBadInput, "the disparity range is wider than the images");

  cv::Mat base_fixed, measured, filled;
  std::vector<double> base_ms, ours_ms;
  for (int run = 0; run < args.runs; ++run) {
    auto t0 = std::chrono::steady_clock::now();
    baseline->compute(*left, *right, base_fixed);
    auto t1 = std::chrono::steady_clock::now();
    if (Status s = matcher->compute(*left, *right, measured, &filled); !s)
      return fail("lineloc stereo-eval", 1, s.error().message);
    auto t2 = std::chrono::steady_clock::now();
    base_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    ours_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  cv::Mat base_disp;
  fixed_point_to_disparity(base_fixed, 0, base_disp);
  auto base_score = score_disparity(gt, base_disp, roi, kBadThreshold);
  auto measured_score = score_disparity(gt, measured, roi, kBadThreshold);
  auto filled_score = score_disparity(gt, filled, roi, kBadThreshold);
  for (const auto* s : {&base_score, &measured_score, &filled_score}) {
    if (!*s) return fail("lineloc stereo-eval", kBadInput, args.gt + ": " + s->error().message);
  }
  const double base_t = median(base_ms), ours_t = median(ours_ms), ratio = ours_t / base_t;
  const bool met = filled_score->bad_percent <= kAcceptBad && ratio <= kAcceptRatio;
  if (args.json) {
    nlohmann::json j = {
        {"size", {left->cols, left->rows}},
        {"num_disparities", num_disp},
        {"roi", {roi.x, roi.y, roi.width, roi.height}},
        {"runs", args.runs},
        {"baseline", score_json(*base_score)},
        {"lineloc_measured", score_json(*measured_score)},
        {"lineloc_filled", score_json(*filled_score)},
        {"baseline_ms", base_t},
        {"lineloc_ms", ours_t},
        {"time_ratio", ratio},
        {"acceptance", {{"bad_2_max", kAcceptBad}, {"time_ratio_max", kAcceptRatio}, {"met", met}}}};
    j["baseline"]["ms"] = base_t;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%dx%d, %d disparities, ROI x %d..%d y %d..%d, median of %d runs\n", left->cols, left->rows,
              num_disp, roi.x, roi.x + roi.width - 1, roi.y, roi.y + roi.height - 1, args.runs);
  std::printf("%-26s %9s %9s %10s %11s %10s\n", "", "bad-2.0 %", "density", "valid MAE", "valid bad %",
              "time ms");
  print_row("baseline SGBM_3WAY", *base_score, base_t);
  print_row("lineloc measured", *measured_score, ours_t);
  print_row("lineloc filled (dense)", *filled_score, ours_t);
  std::printf("time ratio lineloc / baseline: %.2f\n", ratio);
  std::printf("acceptance (bad-2.0 of the dense output <= %.0f%% at <= %.1fx the baseline's time): %s\n",
              kAcceptBad, kAcceptRatio, met ? "met" : "NOT met");
  return 0;
}

}  // namespace

void register_stereo_eval_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<StereoEvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stereo-eval",
      "Score lineloc's matcher against a plain SGBM_3WAY baseline (OpenCV samples/cpp/stereo_match.cpp "
      "parameters) on a stereo pair with ground truth (e.g. Middlebury Aloe): bad-2.0 in ximgproc's ROI, "
      "density, error among valid pixels, median time and the time ratio, both measured in this run.");
  cmd->add_option("--left", args->left, "left image, rectified")->required();
  cmd->add_option("--right", args->right, "right image, rectified")->required();
  cmd->add_option("--gt", args->gt, "ground-truth disparity PNG (cv::ximgproc::readGT: 8-bit, 0 = unknown)")
      ->required();
  cmd->add_option("--runs", args->runs, "timed runs of each matcher (median reported)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option(
         "--max-disp", args->max_disp,
         "disparity range of both matchers, rounded up to a multiple of 16 (default: ((width/8)+15)&-16)")
      ->check(CLI::Range(16, 1024));
  cmd->add_option("--options", args->options, "YAML with a `stereo:` section for lineloc's matcher");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  cmd->callback([args, &ctx] { ctx.exit_code = run_stereo_eval(*args); });
}

}  // namespace lineloc::tools

// `lineloc classify`: the building mask of one image (255 where the window is building) and, on request, an
// overlay a person can judge.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/classifier/building_classifier.hpp"
#include "core/common/atomic_write.hpp"
#include "tools/classifier_dataset.hpp"
#include "tools/commands.hpp"

namespace lineloc::tools {
namespace {

struct ClassifyArgs {
  std::string image, model, out, overlay;
  int timing_runs = 0;
};

// Median wall time of `runs` classifications of one image with a reused workspace (the run-time case).
Status print_timing(const BuildingClassifier& classifier, const cv::Mat& image, int runs) {
  ClassifierWorkspace workspace;
  cv::Mat probability;
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    if (Status s = classifier.classify(image, probability, workspace); !s) return s;
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf(
      "classify %dx%d: median %.1f ms, min %.1f ms over %d runs (%d windows, %d support vectors, %d "
      "threads)\n",
      image.cols, image.rows, ms[ms.size() / 2], ms.front(), runs, probability.rows * probability.cols,
      classifier.support_vectors(), cv::getNumThreads());
  return ok_status();
}

Status write_mask_png(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> png;
  try {
    if (!cv::imencode(".png", image, png)) return Error{path + ": PNG encoding failed"};
  } catch (const cv::Exception& e) {
    return Error{path + ": PNG encoding failed: " + e.err};
  }
  return write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

// Each window tinted by P(building) (blue 0 .. red 1), building windows outlined, the threshold in a corner.
cv::Mat draw_overlay(const cv::Mat& bgr, const cv::Mat& probability, int window, float threshold) {
  cv::Mat overlay = bgr.clone();
  for (int r = 0; r < probability.rows; ++r) {
    for (int c = 0; c < probability.cols; ++c) {
      const float p = probability.at<float>(r, c);
      const cv::Rect cell =
          cv::Rect(c * window, r * window, window, window) & cv::Rect(0, 0, bgr.cols, bgr.rows);
      const cv::Scalar tint(255.0 * (1 - p), 40, 255.0 * p);
      cv::Mat roi = overlay(cell);
      cv::addWeighted(roi, 0.6, cv::Mat(roi.size(), roi.type(), tint), 0.4, 0, roi);
      if (p >= threshold) cv::rectangle(overlay, cell, cv::Scalar(255, 255, 255), 1);
    }
  }
  const std::string legend = "P(building): blue 0 .. red 1; outlined: >= " + cv::format("%.2f", threshold);
  cv::putText(overlay, legend, {6, overlay.rows - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3);
  cv::putText(overlay, legend, {6, overlay.rows - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1);
  return overlay;
}

int run_classify(const ClassifyArgs& args) {
  auto classifier = BuildingClassifier::load(args.model);
  if (!classifier) {
    std::cerr << "lineloc: " << classifier.error().message << "\n";
    return 2;
  }
  auto image = read_bgr_image(args.image);
  if (!image) {
    std::cerr << "lineloc: " << image.error().message << "\n";
    return 2;
  }
  cv::Mat probability;
  if (Status s = classifier->classify(*image, probability); !s) {
    std::cerr << "lineloc: " << args.image << ": " << s.error().message << "\n";
    return 1;
  }
  if (args.timing_runs > 0) {
    if (Status s = print_timing(*classifier, *image, args.timing_runs); !s) {
      std::cerr << "lineloc: " << args.image << ": " << s.error().message << "\n";
      return 1;
    }
  }
  const int w = classifier->window();
  cv::Mat mask(image->size(), CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x)
      mask.at<uchar>(y, x) = probability.at<float>(y / w, x / w) >= classifier->threshold() ? 255 : 0;
  }
  if (Status s = write_mask_png(args.out, mask); !s) {
    std::cerr << "lineloc: " << s.error().message << "\n";
    return 1;
  }
  if (!args.overlay.empty()) {
    if (Status s =
            write_mask_png(args.overlay, draw_overlay(*image, probability, w, classifier->threshold()));
        !s) {
      std::cerr << "lineloc: " << s.error().message << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace

void register_classify_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ClassifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "classify", "Building mask of an image: 255 where the model calls the window building, 0 elsewhere.");
  cmd->add_option("IMAGE", args->image, "image to classify (any format OpenCV reads)")->required();
  cmd->add_option("--model", args->model, "classifier model (e.g. config/classifier/camvid.yaml)")
      ->required();
  cmd->add_option("--out", args->out, "mask PNG to write, the image's size")->required();
  cmd->add_option("--overlay", args->overlay, "also write the image with windows tinted by P(building)");
  cmd->add_option("--time", args->timing_runs,
                  "also classify the image N more times and print the median time")
      ->check(CLI::Range(1, 1000));
  cmd->callback([args, &ctx] { ctx.exit_code = run_classify(*args); });
}

}  // namespace lineloc::tools

#include "core/classifier/labelled_windows.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/classifier/window_labels.hpp"

namespace lineloc {

Result<LabelledWindows> extract_labelled_windows(const std::vector<LabelledImage>& images,
                                                 const FeatureOptions& options, int ignore_class,
                                                 const ImageProgress& progress) {
  LabelledWindows out;
  FeatureWorkspace workspace;
  cv::Mat features;
  std::vector<cv::Mat> rows;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const LabelledImage& im = images[i];
    if (im.bgr.size() != im.labels.size())
      return Error{im.image_name + " (" + std::to_string(im.bgr.cols) + "x" + std::to_string(im.bgr.rows) +
                   ") and " + im.label_name + " (" + std::to_string(im.labels.cols) + "x" +
                   std::to_string(im.labels.rows) + ") differ in size"};
    auto labels = window_majority_labels(im.labels, options.window, ignore_class);
    if (!labels) return Error{im.label_name + ": " + labels.error().message};
    if (Status s = compute_window_features(im.bgr, options, workspace, features); !s)
      return Error{im.image_name + ": " + s.error().message};
    for (int w = 0; w < features.rows; ++w) {
      const int label = (*labels)[static_cast<std::size_t>(w)];
      if (label < 0) continue;
      rows.push_back(features.row(w).clone());
      out.classes.push_back(label);
      out.image.push_back(static_cast<int>(i));
    }
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(images.size()));
  }
  if (!rows.empty()) cv::vconcat(rows, out.features);
  return out;
}

std::vector<int> balanced_subsample(const std::vector<int>& classes, int building_class, int max_windows,
                                    unsigned seed, int hard_class, double hard_weight) {
  std::map<int, std::vector<int>> by_class;
  for (std::size_t i = 0; i < classes.size(); ++i) by_class[classes[i]].push_back(static_cast<int>(i));
  std::mt19937 rng(seed);
  for (auto& [cls, members] : by_class) std::shuffle(members.begin(), members.end(), rng);

  std::map<int, int> quota;
  const auto building = by_class.find(building_class);
  const int n_building = building == by_class.end() ? 0 : static_cast<int>(building->second.size());
  quota[building_class] = std::min(n_building, max_windows / 2);
  // Water-filling over the other classes: weights sqrt(count) (times hard_weight for hard_class), capped by
  // count, leftovers redistributed.
  int remaining = max_windows - quota[building_class];
  std::vector<int> open;
  for (const auto& [cls, members] : by_class) {
    if (cls != building_class) open.push_back(cls);
  }
  const auto weight_of = [&](int cls) {
    return std::sqrt(static_cast<double>(by_class[cls].size())) * (cls == hard_class ? hard_weight : 1.0);
  };
  while (remaining > 0 && !open.empty()) {
    double weight = 0;
    for (int cls : open) weight += weight_of(cls);
    int given = 0;
    std::vector<int> still_open;
    for (int cls : open) {
      const int have = static_cast<int>(by_class[cls].size()) - quota[cls];
      const int share = std::max(1, static_cast<int>(remaining * weight_of(cls) / weight));
      const int take = std::min({have, share, remaining - given});
      quota[cls] += take;
      given += take;
      if (quota[cls] < static_cast<int>(by_class[cls].size())) still_open.push_back(cls);
    }
    remaining -= given;
    if (given == 0) break;
    open = std::move(still_open);
  }
  std::vector<int> picked;
  for (const auto& [cls, members] : by_class) {
    picked.insert(picked.end(), members.begin(), members.begin() + quota[cls]);
  }
  std::sort(picked.begin(), picked.end());
  return picked;
}

}  // namespace lineloc

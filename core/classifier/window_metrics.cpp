#include "core/classifier/window_metrics.hpp"

#include <limits>

namespace lineloc {
namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
}

void WindowConfusion::add(const std::vector<int>& classes, const std::vector<bool>& called,
                          const std::vector<double>& weights) {
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    ClassConfusion& c = by_class[classes[i]];
    (called[i] ? c.building : c.not_building) += w;
  }
}

double WindowConfusion::balanced_accuracy(int building_class) const {
  double tp = 0, fn = 0, tn = 0, fp = 0;
  for (const auto& [cls, c] : by_class) {
    if (cls == building_class) {
      tp += c.building;
      fn += c.not_building;
    } else {
      fp += c.building;
      tn += c.not_building;
    }
  }
  if (tp + fn <= 0 || tn + fp <= 0) return kNan;
  return 0.5 * (tp / (tp + fn) + tn / (tn + fp));
}

double WindowConfusion::accuracy(int building_class) const {
  double right = 0, all = 0;
  for (const auto& [cls, c] : by_class) {
    right += cls == building_class ? c.building : c.not_building;
    all += c.total();
  }
  return all > 0 ? right / all : kNan;
}

double WindowConfusion::called_building_rate(int cls) const {
  const auto it = by_class.find(cls);
  if (it == by_class.end() || it->second.total() <= 0) return kNan;
  return it->second.building / it->second.total();
}

}  // namespace lineloc

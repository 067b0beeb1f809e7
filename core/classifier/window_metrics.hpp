// Window-level figures of a building classifier: a confusion matrix by true class (called building or
// not), balanced accuracy building-vs-rest, and the share of tree windows called building.
#pragma once

#include <map>
#include <vector>

namespace lineloc {

struct ClassConfusion {
  double building = 0;      // windows of this true class called building
  double not_building = 0;  // ...called not building
  double total() const { return building + not_building; }
};

struct WindowConfusion {
  std::map<int, ClassConfusion> by_class;  // true class -> counts (weighted when weights are given)

  // Adds windows; weights empty = 1 each.
  void add(const std::vector<int>& classes, const std::vector<bool>& called_building,
           const std::vector<double>& weights = {});
  // Recall of building windows and of all other windows, averaged. NaN when either side has no window.
  double balanced_accuracy(int building_class) const;
  double accuracy(int building_class) const;
  // Share of `cls` windows called building; NaN when there are none.
  double called_building_rate(int cls) const;
};

}  // namespace lineloc

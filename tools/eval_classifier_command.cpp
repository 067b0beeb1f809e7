// `lineloc eval-classifier`: window-level figures of a building classifier on labelled images: the
// confusion matrix by true class, balanced accuracy building-vs-rest and the share of trees called building.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/classifier/classifier_evaluation.hpp"
#include "tools/classifier_dataset.hpp"
#include "tools/commands.hpp"
#include "tools/progress_bar.hpp"

namespace lineloc::tools {
namespace {

struct EvalClassifierArgs {
  std::string images, labels, model;
  int building_class = 1, tree_class = 5, ignore_class = 11;
  std::vector<std::string> names = {"Sky",      "Building",   "Pole",       "Road",
                                    "Pavement", "Tree",       "SignSymbol", "Fence",
                                    "Car",      "Pedestrian", "Bicyclist",  "Unlabelled"};
  bool json = false;
};

std::string class_name(const EvalClassifierArgs& args, int cls) {
  if (cls >= 0 && cls < static_cast<int>(args.names.size()))
    return std::to_string(cls) + " " + args.names[static_cast<std::size_t>(cls)];
  return std::to_string(cls);
}

nlohmann::json classifier_eval_json(const ClassifierEvaluation& e, const EvalClassifierArgs& args,
                                    float threshold) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [cls, c] : e.confusion.by_class) {
    rows.push_back({{"class", cls},
                    {"name", class_name(args, cls)},
                    {"building", c.building},
                    {"not_building", c.not_building}});
  }
  // nlohmann writes NaN (no tree windows) as null.
  return {{"windows", e.windows},
          {"threshold", threshold},
          {"accuracy", e.accuracy},
          {"balanced_accuracy", e.balanced_accuracy},
          {"tree_building_rate", e.tree_building_rate},
          {"confusion", rows}};
}

void print_confusion_table(const ClassifierEvaluation& e, const EvalClassifierArgs& args, float threshold) {
  std::printf("%-16s %10s %10s %8s\n", "true class", "building", "not", "called%");
  for (const auto& [cls, c] : e.confusion.by_class) {
    std::printf("%-16s %10.0f %10.0f %7.1f%%\n", class_name(args, cls).c_str(), c.building, c.not_building,
                100.0 * c.building / c.total());
  }
  std::printf("\nwindows %d, threshold %.2f\n", e.windows, threshold);
  std::printf("accuracy                 %.3f\n", e.accuracy);
  std::printf("balanced accuracy        %.3f (building vs rest)\n", e.balanced_accuracy);
  if (std::isfinite(e.tree_building_rate))
    std::printf("trees called building    %.3f\n", e.tree_building_rate);
  else
    std::printf("trees called building    - (no tree windows)\n");
}

int run_eval_classifier(const EvalClassifierArgs& args) {
  auto classifier = BuildingClassifier::load(args.model);
  if (!classifier) {
    std::cerr << "lineloc: " << classifier.error().message << "\n";
    return 2;
  }
  auto images = load_labelled_images(args.images, args.labels);
  if (!images) {
    std::cerr << "lineloc: " << images.error().message << "\n";
    return 2;
  }
  ProgressBar bar("evaluating");
  auto e =
      evaluate_building_classifier(*classifier, *images, args.building_class, args.tree_class,
                                   args.ignore_class, [&](int done, int total) { bar.update(done, total); });
  bar.finish();
  if (!e) {
    std::cerr << "lineloc: " << e.error().message << "\n";
    return 2;
  }
  if (args.json)
    std::cout << classifier_eval_json(*e, args, classifier->threshold()).dump() << "\n";
  else
    print_confusion_table(*e, args, classifier->threshold());
  return 0;
}

}  // namespace

void register_eval_classifier_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<EvalClassifierArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval-classifier",
      "Evaluate a building classifier on labelled images at its threshold: window confusion matrix (rows = "
      "true "
      "class, columns = called building / not), balanced accuracy building-vs-rest, trees called building.");
  cmd->add_option("--images", args->images, "folder of images")->required();
  cmd->add_option("--labels", args->labels, "folder of label PNGs with the same file names")->required();
  cmd->add_option("--model", args->model, "classifier model (YAML)")->required();
  cmd->add_option("--building-class", args->building_class, "label value of buildings")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  cmd->add_option("--tree-class", args->tree_class, "label value of trees")
      ->capture_default_str()
      ->check(CLI::Range(-1, 255));
  cmd->add_option("--ignore-class", args->ignore_class, "label value whose windows are skipped (-1: none)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 255));
  cmd->add_option("--names", args->names, "class names by label value (default: CamVid's)")->delimiter(',');
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  cmd->callback([args, &ctx] { ctx.exit_code = run_eval_classifier(*args); });
}

}  // namespace lineloc::tools

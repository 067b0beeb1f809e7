// `lineloc train-classifier`: trains the building classifier (DESIGN.md §4) from labelled images, prints
// the cross-validated figures and writes the model YAML atomically.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "core/classifier/classifier_training.hpp"
#include "tools/classifier_dataset.hpp"
#include "tools/commands.hpp"
#include "tools/progress_bar.hpp"

namespace lineloc::tools {
namespace {

struct TrainClassifierArgs {
  std::string images, labels, out, features = "extended";
  std::string command_line;
  ClassifierTrainingOptions options;
};

void print_training_report(const CrossValidationReport& r, const ClassifierTrainingOptions& o) {
  std::printf("windows: %d labelled, %d used for training, %d support vectors\n", r.available_windows,
              r.windows, r.support_vectors);
  std::printf("%d-fold cross-validation (folds by image), at threshold %.2f:\n", r.folds, r.threshold);
  std::printf("  accuracy            %.3f\n", r.accuracy);
  std::printf("  balanced accuracy   %.3f (building vs rest)\n", r.balanced_accuracy);
  if (std::isfinite(r.tree_building_rate))
    std::printf("  trees called building %.3f (target <= %.2f%s)\n", r.tree_building_rate, o.max_tree_rate,
                r.tree_constraint_met ? "" : ", not reachable: threshold maximizes balanced accuracy");
}

int run_train(const TrainClassifierArgs& args) {
  auto set = parse_feature_set(args.features);
  if (!set) {
    std::cerr << "lineloc: --features: " << set.error().message << "\n";
    return 2;
  }
  ClassifierTrainingOptions options = args.options;
  options.features.set = *set;
  if (Status s = validate(options); !s) {
    std::cerr << "lineloc: " << s.error().message << "\n";
    return 2;
  }
  auto images = load_labelled_images(args.images, args.labels);
  if (!images) {
    std::cerr << "lineloc: " << images.error().message << "\n";
    return 2;
  }
  options.provenance["command"] = args.command_line;
  options.provenance["images_dir"] = args.images;
  options.provenance["labels_dir"] = args.labels;
  ProgressBar bar("training");
  auto trained = train_building_classifier(
      *images, options,
      [&](const std::string& stage, int done, int total) { bar.update(done, total, stage); });
  bar.finish();
  if (!trained) {
    std::cerr << "lineloc: " << trained.error().message << "\n";
    return 2;
  }
  print_training_report(trained->report, options);
  if (Status s = trained->classifier.save(args.out); !s) {
    std::cerr << "lineloc: " << s.error().message << "\n";
    return 1;
  }
  std::printf("wrote %s\n", args.out.c_str());
  return 0;
}

}  // namespace

void register_train_classifier_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<TrainClassifierArgs>();
  CLI::App* cmd = app.add_subcommand(
      "train-classifier",
      "Train the building classifier from images and per-pixel label PNGs (pixel value = class; a 16x16 "
      "window's label is its majority class). Pairs files by name, prints cross-validated figures and writes "
      "the model (YAML).");
  ClassifierTrainingOptions& o = args->options;
  cmd->add_option("--images", args->images, "folder of training images")->required();
  cmd->add_option("--labels", args->labels, "folder of label PNGs with the same file names")->required();
  cmd->add_option("--out", args->out, "model file to write (YAML)")->required();
  cmd->add_option("--building-class", o.building_class, "label value of buildings")
      ->required()
      ->check(CLI::Range(0, 255));
  cmd->add_option("--ignore-class", o.ignore_class, "label value whose windows are skipped (-1: none)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 255));
  cmd->add_option("--tree-class", o.tree_class,
                  "label value of trees, for the threshold's tree constraint (-1: none)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 255));
  cmd->add_option(
         "--max-tree-rate", o.max_tree_rate,
         "the threshold maximizes cross-validated balanced accuracy among those calling at most this "
         "share of tree windows building")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--features", args->features, "feature set: paper (the paper's six) or extended")
      ->capture_default_str();
  cmd->add_option("--window", o.features.window, "window size in pixels")
      ->capture_default_str()
      ->check(CLI::Range(4, 128));
  cmd->add_option("--c", o.c, "SVM C")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--gamma", o.gamma, "RBF gamma on the normalized features (50 = the usual 1/(D var) scale)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option(
         "--max-windows", o.max_windows,
         "training windows after class-balanced subsampling (bounds training time and support vectors)")
      ->capture_default_str()
      ->check(CLI::Range(20, 1000000));
  cmd->add_option("--tree-weight", o.tree_weight,
                  "factor on the tree class's share of the non-building windows")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--folds", o.folds, "cross-validation folds (by image)")
      ->capture_default_str()
      ->check(CLI::Range(2, 20));
  cmd->add_option("--seed", o.seed, "seed of the subsampling and the folds")->capture_default_str();
  cmd->callback([args, cmd, &ctx] {
    std::ostringstream line;
    line << "lineloc train-classifier --images " << args->images << " --labels " << args->labels
         << " --building-class " << args->options.building_class;
    for (const CLI::Option* opt : cmd->get_options()) {
      const std::string name = opt->get_name();
      if (opt->count() == 0 || name == "--images" || name == "--labels" || name == "--building-class" ||
          name == "--help")
        continue;
      line << " " << name << " " << opt->as<std::string>();
    }
    args->command_line = line.str();
    ctx.exit_code = run_train(*args);
  });
}

}  // namespace lineloc::tools

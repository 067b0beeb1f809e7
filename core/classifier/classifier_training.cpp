#include "core/classifier/classifier_training.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace lineloc {
namespace {

cv::Ptr<cv::ml::SVM> train_svm(const cv::Mat& samples, const cv::Mat& responses, const ClassifierTrainingOptions& o) {
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(o.c);
  svm->setGamma(o.gamma);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 200000, 1e-3));
  svm->train(samples, cv::ml::ROW_SAMPLE, responses);
  return svm;
}

cv::Mat rows_of(const cv::Mat& m, const std::vector<int>& idx) {
  cv::Mat out(static_cast<int>(idx.size()), m.cols, m.type());
  for (std::size_t i = 0; i < idx.size(); ++i) m.row(idx[i]).copyTo(out.row(static_cast<int>(i)));
  return out;
}

struct Operating {
  float threshold = 0.5f;
  bool tree_ok = true;
};

// Best balanced accuracy over thresholds 0.01 .. 0.99 subject to the tree rate.
Operating choose_threshold(const std::vector<int>& classes, const std::vector<double>& p,
                           const std::vector<double>& weights, const ClassifierTrainingOptions& o) {
  const bool has_trees = o.tree_class >= 0 && std::count(classes.begin(), classes.end(), o.tree_class) > 0;
  Operating best{0.5f, false};
  double best_ba = -1, fallback_ba = -1;
  float fallback = 0.5f;
  std::vector<bool> called(p.size());
  for (int step = 1; step <= 99; ++step) {
    const double t = step / 100.0;
    for (std::size_t i = 0; i < p.size(); ++i) called[i] = p[i] >= t;
    WindowConfusion c;
    c.add(classes, called, weights);
    const double ba = c.balanced_accuracy(o.building_class);
    if (!std::isfinite(ba)) continue;
    if (ba > fallback_ba) {
      fallback_ba = ba;
      fallback = static_cast<float>(t);
    }
    const bool ok = !has_trees || c.called_building_rate(o.tree_class) <= o.max_tree_rate;
    if (ok && ba > best_ba) {
      best_ba = ba;
      best = {static_cast<float>(t), true};
    }
  }
  if (best_ba < 0) return {fallback, false};
  return best;
}

}  // namespace

Status validate(const ClassifierTrainingOptions& o) {
  if (Status s = validate(o.features); !s) return s;
  if (!(o.c > 0) || !std::isfinite(o.c)) return Error{"C must be a positive number"};
  if (!(o.gamma > 0) || !std::isfinite(o.gamma)) return Error{"gamma must be a positive number"};
  if (o.max_windows < 20) return Error{"max_windows must be at least 20"};
  if (!(o.tree_weight > 0) || !std::isfinite(o.tree_weight)) return Error{"tree_weight must be positive"};
  if (o.folds < 2 || o.folds > 20) return Error{"folds must be between 2 and 20"};
  if (o.building_class < 0 || o.building_class > 255) return Error{"the building class must be 0..255"};
  if (o.building_class == o.ignore_class) return Error{"the building class cannot be the ignore class"};
  return ok_status();
}

Result<TrainedClassifier> train_building_classifier(const std::vector<LabelledImage>& images,
                                                    const ClassifierTrainingOptions& o,
                                                    const TrainingProgress& progress) {
  if (Status s = validate(o); !s) return s.error();
  if (images.empty()) return Error{"no training images"};
  const auto report_progress = [&](const std::string& stage, int done, int total) {
    if (progress) progress(stage, done, total);
  };
  auto all = extract_labelled_windows(images, o.features, o.ignore_class,
                                      [&](int done, int total) { report_progress("features", done, total); });
  if (!all) return all.error();
  const std::vector<int> picked = balanced_subsample(all->classes, o.building_class, o.max_windows, o.seed,
                                                     o.tree_class, o.tree_weight);
  std::vector<int> classes;
  std::map<int, int> available, sampled;
  for (int c : all->classes) ++available[c];
  for (int i : picked) {
    classes.push_back(all->classes[static_cast<std::size_t>(i)]);
    ++sampled[classes.back()];
  }
  const int n = static_cast<int>(picked.size());
  const int n_building = sampled[o.building_class];
  if (n_building < o.folds || n - n_building < o.folds)
    return Error{"too few windows: " + std::to_string(n_building) + " building and " +
                 std::to_string(n - n_building) + " other windows (need at least " + std::to_string(o.folds) +
                 " of each)"};
  // Each sampled window stands for available/sampled windows of its class.
  std::vector<double> weights;
  for (int c : classes) weights.push_back(static_cast<double>(available[c]) / sampled[c]);

  cv::Mat samples = rows_of(all->features, picked);
  const FeatureScaling scaling = fit_feature_scaling(samples);
  apply_feature_scaling(scaling, samples);
  cv::Mat responses(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) responses.at<int>(i) = classes[static_cast<std::size_t>(i)] == o.building_class;

  // Folds stratified by class: shuffle within each class, deal round-robin.
  std::vector<int> fold(static_cast<std::size_t>(n));
  {
    std::mt19937 rng(o.seed + 1);
    std::map<int, std::vector<int>> by_class;
    for (int i = 0; i < n; ++i) by_class[classes[static_cast<std::size_t>(i)]].push_back(i);
    int next = 0;
    for (auto& [cls, members] : by_class) {
      std::shuffle(members.begin(), members.end(), rng);
      for (int i : members) fold[static_cast<std::size_t>(i)] = next++ % o.folds;
    }
  }
  std::vector<double> decision(static_cast<std::size_t>(n));
  for (int k = 0; k < o.folds; ++k) {
    std::vector<int> train, held;
    for (int i = 0; i < n; ++i) (fold[static_cast<std::size_t>(i)] == k ? held : train).push_back(i);
    cv::Ptr<cv::ml::SVM> svm = train_svm(rows_of(samples, train), rows_of(responses, train), o);
    cv::Mat d;
    building_decision(*svm, rows_of(samples, held), d);
    for (std::size_t j = 0; j < held.size(); ++j) decision[static_cast<std::size_t>(held[j])] = d.at<float>(static_cast<int>(j));
    report_progress("cross-validation", k + 1, o.folds);
  }
  std::vector<bool> positive;
  for (int c : classes) positive.push_back(c == o.building_class);
  auto platt = fit_platt_sigmoid(decision, positive);
  if (!platt) return platt.error();
  std::vector<double> p;
  for (double d : decision) p.push_back(platt->probability(d));
  const Operating op = choose_threshold(classes, p, weights, o);

  CrossValidationReport report;
  report.folds = o.folds;
  report.windows = n;
  report.available_windows = static_cast<int>(all->classes.size());
  report.threshold = op.threshold;
  report.tree_constraint_met = op.tree_ok;
  std::vector<bool> called;
  for (double v : p) called.push_back(v >= op.threshold);
  report.confusion.add(classes, called, weights);
  report.accuracy = report.confusion.accuracy(o.building_class);
  report.balanced_accuracy = report.confusion.balanced_accuracy(o.building_class);
  report.tree_building_rate = report.confusion.called_building_rate(o.tree_class);

  ClassifierModel model;
  model.features = o.features;
  model.scaling = scaling;
  model.svm = train_svm(samples, responses, o);
  report_progress("final", 1, 1);
  report.support_vectors = model.svm->getSupportVectors().rows;
  model.platt = *platt;
  model.threshold = op.threshold;
  model.provenance = o.provenance;
  const auto put = [&](const std::string& key, const std::string& value) { model.provenance[key] = value; };
  put("images", std::to_string(images.size()));
  put("training_windows", std::to_string(n));
  put("available_windows", std::to_string(report.available_windows));
  put("building_class", std::to_string(o.building_class));
  put("ignore_class", std::to_string(o.ignore_class));
  put("tree_class", std::to_string(o.tree_class));
  put("c", std::to_string(o.c));
  put("gamma", std::to_string(o.gamma));
  put("seed", std::to_string(o.seed));
  put("cv_folds", std::to_string(o.folds));
  put("cv_accuracy", std::to_string(report.accuracy));
  put("cv_balanced_accuracy", std::to_string(report.balanced_accuracy));
  put("cv_tree_building_rate", std::to_string(report.tree_building_rate));
  auto classifier = BuildingClassifier::from_model(std::move(model));
  if (!classifier) return classifier.error();
  return TrainedClassifier{std::move(*classifier), std::move(report)};
}

}  // namespace lineloc

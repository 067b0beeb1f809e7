// The model file: OpenCV FileStorage YAML. Layout (version 1):
//   lineloc_building_classifier: 1
//   feature_set: extended | paper, feature_names: [...]
//   window, canny_low, canny_high, hough_angles, lbp_threshold
//   normalization: {offset: [...], scale: [...]}    (see feature_scaling.hpp)
//   platt: {a, b}, threshold
//   provenance: {key: "value", ...}
//   svm: the cv::ml::SVM as OpenCV writes it (support vectors base64-packed to keep the file small)
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/classifier/building_classifier.hpp"
#include "core/common/atomic_write.hpp"

namespace lineloc {
namespace {

template <typename T>
void write_vector(cv::FileStorage& fs, const char* key, const std::vector<T>& v) {
  fs << key << "[:";
  for (const T& x : v) fs << x;
  fs << "]";
}

// Reads a required key; a missing or mistyped one is a clear error rather than OpenCV's default value.
Result<double> read_number(const cv::FileNode& parent, const char* key) {
  const cv::FileNode n = parent[key];
  if (n.empty() || (!n.isReal() && !n.isInt()))
    return Error{std::string("missing or non-numeric '") + key + "'"};
  return static_cast<double>(n);
}

Result<std::vector<float>> float_list(const cv::FileNode& parent, const char* key, int expected) {
  const cv::FileNode n = parent[key];
  if (!n.isSeq() || static_cast<int>(n.size()) != expected)
    return Error{std::string("'") + key + "' must be a list of " + std::to_string(expected) + " numbers"};
  std::vector<float> v;
  for (const cv::FileNode& x : n) {
    if (!x.isReal() && !x.isInt()) return Error{std::string("'") + key + "' holds a non-number"};
    v.push_back(static_cast<float>(static_cast<double>(x)));
  }
  return v;
}

Result<ClassifierModel> parse_model(const cv::FileStorage& fs) {
  const cv::FileNode root = fs.root();
  const cv::FileNode version = root["lineloc_building_classifier"];
  if (version.empty())
    return Error{"not a lineloc building classifier (no 'lineloc_building_classifier' key)"};
  if (!version.isInt() || static_cast<int>(version) != kClassifierModelVersion)
    return Error{"unsupported model version " +
                 static_cast<std::string>(version.isInt() ? std::to_string(static_cast<int>(version)) : "?") +
                 " (this build reads version " + std::to_string(kClassifierModelVersion) + ")"};
  ClassifierModel m;
  if (!root["feature_set"].isString()) return Error{"missing 'feature_set'"};
  auto set = parse_feature_set(static_cast<std::string>(root["feature_set"]));
  if (!set) return set.error();
  m.features.set = *set;
  for (auto [key, target] : {std::pair{"window", &m.features.window},
                             {"hough_angles", &m.features.hough_angles},
                             {"lbp_threshold", &m.features.lbp_threshold}}) {
    auto v = read_number(root, key);
    if (!v) return v.error();
    *target = static_cast<int>(*v);
  }
  for (auto [key, target] :
       {std::pair{"canny_low", &m.features.canny_low}, {"canny_high", &m.features.canny_high}}) {
    auto v = read_number(root, key);
    if (!v) return v.error();
    *target = *v;
  }
  const int d = feature_count(m.features.set);
  const cv::FileNode norm = root["normalization"];
  if (!norm.isMap()) return Error{"missing 'normalization'"};
  auto offset = float_list(norm, "offset", d);
  if (!offset) return Error{"normalization: " + offset.error().message};
  auto scale = float_list(norm, "scale", d);
  if (!scale) return Error{"normalization: " + scale.error().message};
  m.scaling = FeatureScaling{std::move(*offset), std::move(*scale)};
  const cv::FileNode platt = root["platt"];
  if (!platt.isMap()) return Error{"missing 'platt'"};
  auto a = read_number(platt, "a"), b = read_number(platt, "b"), threshold = read_number(root, "threshold");
  if (!a || !b) return Error{"platt: " + (a ? b : a).error().message};
  if (!threshold) return threshold.error();
  m.platt = PlattSigmoid{*a, *b};
  m.threshold = static_cast<float>(*threshold);
  const cv::FileNode provenance = root["provenance"];
  if (provenance.isMap()) {
    for (const cv::FileNode& n : provenance) {
      if (n.isString()) m.provenance[n.name()] = static_cast<std::string>(n);
    }
  }
  const cv::FileNode svm = root["svm"];
  if (!svm.isMap()) return Error{"missing 'svm'"};
  m.svm = cv::ml::SVM::create();
  m.svm->read(svm);  // throws cv::Exception on malformed content; caught by load()
  return m;
}

}  // namespace

Result<BuildingClassifier> BuildingClassifier::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open: " + std::strerror(errno)};
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) return Error{path.string() + ": empty file"};
  if (text.str().rfind("%YAML", 0) != 0)
    return Error{path.string() + ": not a model file (an OpenCV YAML file starts with '%YAML:1.0')"};
  try {
    cv::FileStorage fs(text.str(),
                       cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return Error{path.string() + ": not a YAML file OpenCV can read"};
    auto model = parse_model(fs);
    if (!model) return Error{path.string() + ": " + model.error().message};
    auto classifier = from_model(std::move(*model));
    if (!classifier) return Error{path.string() + ": " + classifier.error().message};
    return classifier;
  } catch (const cv::Exception& e) {
    return Error{path.string() + ": corrupt model file: " + e.err};
  } catch (const std::exception& e) {
    return Error{path.string() + ": corrupt model file: " + e.what()};
  }
}

Status BuildingClassifier::save(const std::filesystem::path& path) const {
  std::string text;
  try {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64);
    const ClassifierModel& m = model_;
    fs << "lineloc_building_classifier" << kClassifierModelVersion;
    fs << "feature_set" << feature_set_name(m.features.set);
    write_vector(fs, "feature_names", feature_names(m.features.set));
    fs << "window" << m.features.window << "canny_low" << m.features.canny_low << "canny_high"
       << m.features.canny_high << "hough_angles" << m.features.hough_angles << "lbp_threshold"
       << m.features.lbp_threshold;
    fs << "normalization"
       << "{";
    write_vector(fs, "offset", m.scaling.offset);
    write_vector(fs, "scale", m.scaling.scale);
    fs << "}";
    fs << "platt"
       << "{"
       << "a" << m.platt.a << "b" << m.platt.b << "}";
    fs << "threshold" << m.threshold;
    fs << "provenance"
       << "{";
    for (const auto& [key, value] : m.provenance) fs << key << value;
    fs << "}";
    fs << "svm"
       << "{";
    m.svm->write(fs);
    fs << "}";
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    return Error{path.string() + ": cannot encode the model: " + e.err};
  }
  return write_file_atomically(path, text);
}

}  // namespace lineloc

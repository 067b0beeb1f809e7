#include "core/classifier/rbf_decision.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <opencv2/core/utility.hpp>

namespace lineloc {
namespace {
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr int kBlockRows = 64;  // rows per block: the block's kernel values stay in cache
}  // namespace

Result<RbfDecision> RbfDecision::from_svm(const cv::ml::SVM& svm) {
  if (!svm.isTrained() || svm.getKernelType() != cv::ml::SVM::RBF) return Error{"not a trained RBF SVM"};
  const cv::Mat sv = svm.getSupportVectors();
  cv::Mat alpha, index;
  const double rho = svm.getDecisionFunction(0, alpha, index);
  if (sv.empty() || sv.type() != CV_32F || alpha.total() != index.total() || alpha.empty())
    return Error{"the SVM's support vectors and coefficients do not match"};
  RbfDecision d;
  d.vectors_.create(static_cast<int>(index.total()), sv.cols, CV_32F);
  d.alpha_.create(static_cast<int>(index.total()), 1, CV_32F);
  cv::Mat alpha64;
  alpha.convertTo(alpha64, CV_64F);
  for (int i = 0; i < d.vectors_.rows; ++i) {
    const int k = index.at<int>(i);
    if (k < 0 || k >= sv.rows) return Error{"the SVM's support-vector index is out of range"};
    sv.row(k).copyTo(d.vectors_.row(i));
    d.alpha_.at<float>(i) = static_cast<float>(-alpha64.at<double>(i));
  }
  d.norms_.create(d.vectors_.rows, 1, CV_32F);
  for (int i = 0; i < d.vectors_.rows; ++i)
    d.norms_.at<float>(i) = static_cast<float>(d.vectors_.row(i).dot(d.vectors_.row(i)));
  d.rho_ = static_cast<float>(-rho);
  d.gamma_ = static_cast<float>(svm.getGamma());
  return d;
}

void RbfDecision::evaluate(const cv::Mat& scaled, cv::Mat& decision) const {
  CV_Assert(scaled.type() == CV_32F && scaled.cols == vectors_.cols && scaled.isContinuous());
  decision.create(scaled.rows, 1, CV_32F);
  const int m = vectors_.rows, d = vectors_.cols;
  const Eigen::Map<const RowMatrix> sv(vectors_.ptr<float>(), m, d);
  const Eigen::Map<const Eigen::VectorXf> norms(norms_.ptr<float>(), m);
  const Eigen::Map<const Eigen::VectorXf> alpha(alpha_.ptr<float>(), m);
  const int blocks = (scaled.rows + kBlockRows - 1) / kBlockRows;
  cv::parallel_for_(cv::Range(0, blocks), [&](const cv::Range& range) {
    RowMatrix kernel;
    for (int b = range.start; b < range.end; ++b) {
      const int r0 = b * kBlockRows, n = std::min(kBlockRows, scaled.rows - r0);
      const Eigen::Map<const RowMatrix> x(scaled.ptr<float>(r0), n, d);
      kernel.noalias() = x * sv.transpose();  // n x m dot products
      const Eigen::VectorXf xnorms = x.rowwise().squaredNorm();
      // |x - s|^2 = |x|^2 + |s|^2 - 2 x.s, clamped at 0 against rounding.
      kernel = ((-2.f * kernel).colwise() + xnorms).rowwise() + norms.transpose();
      kernel = (kernel.array().max(0.f) * -gamma_).exp().matrix();
      const Eigen::VectorXf sums = kernel * alpha;
      for (int i = 0; i < n; ++i) decision.at<float>(r0 + i) = sums[i] - rho_;
    }
  });
}

}  // namespace lineloc

#include "doorsim/ensemble/classifier.h"

#include <fmt/format.h>

namespace doorsim::ensemble {

std::string ClassifierSpec::name() const {
  switch (family) {
    case ClassifierFamily::kKnn: return fmt::format("KNN-{}", parameter);
    case ClassifierFamily::kSvmLinear: return "SVM-LIN";
    case ClassifierFamily::kSvmRbf: return "SVM-RBF";
    case ClassifierFamily::kAdaDiscrete: return fmt::format("ADA-DSC-{}", parameter);
    case ClassifierFamily::kAdaReal: return fmt::format("ADA-REAL-{}", parameter);
    case ClassifierFamily::kRandomTrees: return fmt::format("RT-{}", parameter);
  }
  return "?";
}

const std::vector<ClassifierSpec>& thesis_classifiers() {
  static const std::vector<ClassifierSpec> all = {
      {ClassifierFamily::kAdaDiscrete, 2}, {ClassifierFamily::kAdaDiscrete, 5}, {ClassifierFamily::kAdaReal, 2},
      {ClassifierFamily::kAdaReal, 5},     {ClassifierFamily::kKnn, 3},         {ClassifierFamily::kKnn, 7},
      {ClassifierFamily::kKnn, 11},        {ClassifierFamily::kKnn, 21},        {ClassifierFamily::kRandomTrees, 3},
      {ClassifierFamily::kRandomTrees, 7}, {ClassifierFamily::kRandomTrees, 19}, {ClassifierFamily::kSvmLinear, 0},
      {ClassifierFamily::kSvmRbf, 0}};
  return all;
}

std::optional<ClassifierSpec> classifier_from_name(const std::string& name) {
  for (const auto& s : thesis_classifiers()) {
    if (s.name() == name) return s;
  }
  return std::nullopt;
}

BinaryClassifier BinaryClassifier::train(const ClassifierSpec& spec, const cv::Mat& samples, const cv::Mat& labels,
                                         std::uint64_t seed) {
  CV_Assert(samples.type() == CV_32F && labels.type() == CV_32S && samples.rows == labels.rows);
  // OpenCV's trainers draw from its global RNG (SVM's cross-validation folds, random trees'
  // feature subsets): seed it so a configuration trains the same model every time.
  cv::theRNG().state = seed ? seed : 1;
  BinaryClassifier c;
  c.spec_ = spec;
  const auto data = cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels);
  switch (spec.family) {
    case ClassifierFamily::kKnn: {
      auto knn = cv::ml::KNearest::create();
      knn->setDefaultK(spec.parameter);
      knn->setIsClassifier(true);
      knn->train(data);
      c.model_ = knn;
      break;
    }
    case ClassifierFamily::kSvmLinear:
    case ClassifierFamily::kSvmRbf: {
      auto svm = cv::ml::SVM::create();
      svm->setType(cv::ml::SVM::C_SVC);
      const bool rbf = spec.family == ClassifierFamily::kSvmRbf;
      svm->setKernel(rbf ? cv::ml::SVM::RBF : cv::ml::SVM::LINEAR);
      svm->setTermCriteria({cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 2000, 1e-4});
      // A bounded automatic search, 3 folds: C over 10^-2 … 10^3 (linear) or 10^-1 … 10^3 (RBF);
      // gamma 0.1/D, 1/D, 10/D for D features. The features are z-scored (and rotated by PCA),
      // so the squared distance between two samples is about 2·D·(retained variance): gamma
      // near 1/D is the kernel's natural scale, and a grid around it needs 3 values, not 6.
      const double dim = std::max(1, samples.cols);
      const cv::ml::ParamGrid c_grid = rbf ? cv::ml::ParamGrid(0.1, 1e4, 10) : cv::ml::ParamGrid(0.01, 1e4, 10);
      const cv::ml::ParamGrid gamma_grid(0.1 / dim, 100.0 / dim, 10);
      svm->trainAuto(data, 3, c_grid, rbf ? gamma_grid : cv::ml::ParamGrid(1, 1, 0),
                     cv::ml::ParamGrid(0, 0, 0), cv::ml::ParamGrid(0, 0, 0), cv::ml::ParamGrid(0, 0, 0),
                     cv::ml::ParamGrid(0, 0, 0), true);
      c.model_ = svm;
      break;
    }
    case ClassifierFamily::kAdaDiscrete:
    case ClassifierFamily::kAdaReal: {
      auto boost = cv::ml::Boost::create();
      boost->setBoostType(spec.family == ClassifierFamily::kAdaReal ? cv::ml::Boost::REAL : cv::ml::Boost::DISCRETE);
      boost->setWeakCount(100);
      boost->setMaxDepth(spec.parameter);
      boost->setUseSurrogates(false);
      boost->train(data);
      c.model_ = boost;
      break;
    }
    case ClassifierFamily::kRandomTrees: {
      auto rt = cv::ml::RTrees::create();
      rt->setMaxDepth(spec.parameter);
      rt->setMinSampleCount(2);
      rt->setCalculateVarImportance(false);
      rt->setTermCriteria({cv::TermCriteria::MAX_ITER, 100, 0});
      rt->train(data);
      c.model_ = rt;
      break;
    }
  }
  return c;
}

cv::Mat BinaryClassifier::predict(const cv::Mat& samples) const {
  cv::Mat raw;
  model_->predict(samples, raw);
  cv::Mat labels(samples.rows, 1, CV_32S);
  for (int i = 0; i < samples.rows; ++i) labels.at<int>(i) = raw.at<float>(i) > 0.5f ? 1 : 0;
  return labels;
}

}  // namespace doorsim::ensemble

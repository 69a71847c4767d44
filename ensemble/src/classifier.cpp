#include "doorsim/ensemble/classifier.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sstream>
#include <stdexcept>

#include "doorsim/ensemble/svm_search.h"

namespace doorsim::ensemble {

std::string ClassifierSpec::name() const {
  switch (family) {
    case ClassifierFamily::kKnn: return fmt::format("KNN-{}", parameter);
    case ClassifierFamily::kSvmLinear: return balanced ? "SVM-LIN-BAL" : "SVM-LIN";
    case ClassifierFamily::kSvmRbf: return balanced ? "SVM-RBF-BAL" : "SVM-RBF";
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
  for (const auto family : {ClassifierFamily::kSvmLinear, ClassifierFamily::kSvmRbf}) {
    const ClassifierSpec s{family, 0, true};
    if (s.name() == name) return s;
  }
  return std::nullopt;
}

cv::Ptr<cv::ml::SVM> without_uncompressed_support_vectors(const cv::Ptr<cv::ml::SVM>& svm) {
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  svm->write(out);
  std::istringstream in(out.releaseAndGetString());
  // OpenCV writes the model's keys at column 0 and a key's block indented under it: drop the two
  // uncompressed_* keys and their blocks, keep every other line as written.
  std::string kept, line;
  bool dropping = false;
  while (std::getline(in, line)) {
    const bool key = !line.empty() && line[0] != ' ';
    if (key) dropping = line.rfind("uncompressed_sv_total:", 0) == 0 || line.rfind("uncompressed_support_vectors:", 0) == 0;
    if (!dropping) kept += line + "\n";
  }
  cv::FileStorage back(kept, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  auto compact = cv::ml::SVM::create();
  compact->read(back.root());
  if (!compact->isTrained() || compact->getSupportVectors().rows != svm->getSupportVectors().rows) {
    throw std::runtime_error("linear SVM: the model did not read back without its uncompressed support vectors");
  }
  return compact;
}

BinaryClassifier BinaryClassifier::train(const ClassifierSpec& spec, const cv::Mat& samples, const cv::Mat& labels,
                                         std::uint64_t seed, const std::vector<int>& groups) {
  CV_Assert(samples.type() == CV_32F && labels.type() == CV_32S && samples.rows == labels.rows);
  // OpenCV's trainers draw from its global RNG (SVM's cross-validation folds, random trees'
  // feature subsets): seed it so a configuration trains the same model every time.
  cv::theRNG().state = seed ? seed : 1;
  BinaryClassifier c;
  c.spec_ = spec;
  c.training_rows_ = samples.rows;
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
      svm->setTermCriteria(svm_termination());
      // A bounded search over C and γ on 3 grouped, stratified inner folds (svm_search.h), then
      // the model on every row with the pair chosen.
      const SvmKernel kernel = rbf ? SvmKernel::kRbf : SvmKernel::kLinear;
      const SvmParameters best = search_svm_parameters(kernel, samples, labels, svm_c_values(kernel),
                                                       svm_gamma_values(kernel, samples.cols), 3, seed, groups,
                                                       spec.balanced);
      svm->setC(best.c);
      if (rbf) svm->setGamma(best.gamma);
      if (spec.balanced) svm->setClassWeights(balanced_class_weights(labels));
      svm->train(data);
      spdlog::debug("svm: {} trained with C {} gamma {:.4g} on {} rows: {} support vectors", spec.name(), best.c,
                    best.gamma, samples.rows, svm->getSupportVectors().rows);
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

BinaryClassifier BinaryClassifier::for_storage() const {
  BinaryClassifier c = *this;
  if (spec_.family == ClassifierFamily::kSvmLinear) c.model_ = without_uncompressed_support_vectors(model_.dynamicCast<cv::ml::SVM>());
  return c;
}

cv::Mat BinaryClassifier::predict(const cv::Mat& samples) const {
  const cv::Mat s = scores(samples);
  cv::Mat labels(samples.rows, 1, CV_32S);
  for (int i = 0; i < samples.rows; ++i) labels.at<int>(i) = s.at<float>(i) > 0.0f ? 1 : 0;
  return labels;
}

cv::Mat BinaryClassifier::scores(const cv::Mat& samples) const { return classifier_scores(spec_.family, *model_, samples); }

std::size_t BinaryClassifier::memory_bytes() const { return classifier_memory_bytes(spec_.family, *model_, training_rows_); }

cv::Ptr<cv::ml::StatModel> empty_classifier(ClassifierFamily family) {
  switch (family) {
    case ClassifierFamily::kKnn: return cv::ml::KNearest::create();
    case ClassifierFamily::kSvmLinear:
    case ClassifierFamily::kSvmRbf: return cv::ml::SVM::create();
    case ClassifierFamily::kAdaDiscrete:
    case ClassifierFamily::kAdaReal: return cv::ml::Boost::create();
    case ClassifierFamily::kRandomTrees: return cv::ml::RTrees::create();
  }
  return {};
}

cv::Mat classifier_scores(ClassifierFamily family, const cv::ml::StatModel& model, const cv::Mat& samples) {
  cv::Mat out(samples.rows, 1, CV_32F);
  if (samples.rows == 0) return out;
  switch (family) {
    case ClassifierFamily::kKnn: {
      const auto& knn = dynamic_cast<const cv::ml::KNearest&>(model);
      const int k = knn.getDefaultK();
      cv::Mat result, neighbours;
      knn.findNearest(samples, k, result, neighbours);
      for (int i = 0; i < samples.rows; ++i) {
        int ones = 0;
        for (int j = 0; j < neighbours.cols; ++j) ones += neighbours.at<float>(i, j) > 0.5f;
        out.at<float>(i) = 2.0f * ones / static_cast<float>(neighbours.cols) - 1.0f;
      }
      break;
    }
    case ClassifierFamily::kSvmLinear:
    case ClassifierFamily::kSvmRbf: {
      // OpenCV's two-class decision value is positive for the smaller label (0).
      cv::Mat raw;
      model.predict(samples, raw, cv::ml::StatModel::RAW_OUTPUT);
      for (int i = 0; i < samples.rows; ++i) out.at<float>(i) = std::tanh(-raw.at<float>(i));
      break;
    }
    case ClassifierFamily::kAdaDiscrete:
    case ClassifierFamily::kAdaReal: {
      cv::Mat raw;
      model.predict(samples, raw, cv::ml::StatModel::RAW_OUTPUT);
      for (int i = 0; i < samples.rows; ++i) out.at<float>(i) = std::tanh(raw.at<float>(i));
      break;
    }
    case ClassifierFamily::kRandomTrees: {
      const auto& rt = dynamic_cast<const cv::ml::RTrees&>(model);
      cv::Mat votes;  // first row: the class labels; then one row of vote counts per sample
      rt.getVotes(samples, votes, 0);
      int one = -1;
      for (int c = 0; c < votes.cols; ++c)
        if (votes.at<int>(0, c) == 1) one = c;
      for (int i = 0; i < samples.rows; ++i) {
        int total = 0;
        for (int c = 0; c < votes.cols; ++c) total += votes.at<int>(i + 1, c);
        const int ones = one >= 0 ? votes.at<int>(i + 1, one) : 0;
        out.at<float>(i) = total ? 2.0f * ones / static_cast<float>(total) - 1.0f : -1.0f;
      }
      break;
    }
  }
  return out;
}

std::size_t classifier_memory_bytes(ClassifierFamily family, const cv::ml::StatModel& model, int training_rows) {
  const std::size_t dims = static_cast<std::size_t>(std::max(0, model.getVarCount()));
  switch (family) {
    case ClassifierFamily::kKnn:  // every training sample and its response, as floats
      return static_cast<std::size_t>(training_rows) * (dims + 1) * sizeof(float);
    case ClassifierFamily::kSvmLinear:
    case ClassifierFamily::kSvmRbf: {
      const auto& svm = dynamic_cast<const cv::ml::SVM&>(model);
      const cv::Mat sv = svm.getSupportVectors();
      return sv.total() * sv.elemSize() + static_cast<std::size_t>(sv.rows) * (sizeof(double) + sizeof(int));
    }
    case ClassifierFamily::kAdaDiscrete:
    case ClassifierFamily::kAdaReal:
    case ClassifierFamily::kRandomTrees: {
      const auto& trees = dynamic_cast<const cv::ml::DTrees&>(model);
      return trees.getNodes().size() * sizeof(cv::ml::DTrees::Node) +
             trees.getSplits().size() * sizeof(cv::ml::DTrees::Split) + trees.getSubsets().size() * sizeof(int) +
             trees.getRoots().size() * sizeof(int);
    }
  }
  return 0;
}

}  // namespace doorsim::ensemble

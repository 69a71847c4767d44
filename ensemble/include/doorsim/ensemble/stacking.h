#pragma once
// The stacking classifier (thesis 6.2.5, 8.4): a multilayer perceptron (cv::ml::ANN_MLP) over the
// scores of a set of binary classifiers, with three outputs (Types 0, 1, 2) trained towards ±1;
// the largest output is the type, and the gap to the runner-up is the margin the safety
// operating point thresholds.
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <cstdint>
#include <vector>

#include "doorsim/ensemble/metrics.h"

namespace doorsim::ensemble {

class StackingMlp {
 public:
  /// `inputs` N×M CV_32F (binary-classifier scores), `types` 0/1/2. Hidden layers of
  /// max(8, 2·M) units each; RPROP; deterministic from `seed`.
  static StackingMlp train(const cv::Mat& inputs, const std::vector<int>& types, int hidden_layers,
                           std::uint64_t seed);
  /// N×3 CV_32F outputs.
  cv::Mat outputs(const cv::Mat& inputs) const;
  int hidden_layers() const { return hidden_layers_; }
  int inputs() const { return inputs_; }
  cv::Ptr<cv::ml::ANN_MLP> model() const { return mlp_; }

  void write(cv::FileStorage& fs, const std::string& name) const;
  static StackingMlp read(const cv::FileNode& node);

 private:
  cv::Ptr<cv::ml::ANN_MLP> mlp_;
  int hidden_layers_ = 0, inputs_ = 0;
};

/// The argmax type of a row of outputs and its margin over the runner-up.
int argmax_type(const float* outputs, float* margin = nullptr);

/// Multi-class results: a 3×3 confusion matrix (rows truth, columns prediction) and the macro
/// average over the three types of the one-vs-rest metrics (what "the ensemble's F0.5" means).
struct MultiClassResult {
  std::int64_t confusion[3][3] = {};
  Confusion per_type[3];
  Metrics per_type_metrics[3];
  Metrics macro;
};
MultiClassResult evaluate_types(const std::vector<int>& truth, const std::vector<int>& predicted);

}  // namespace doorsim::ensemble

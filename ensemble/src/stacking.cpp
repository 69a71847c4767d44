#include "doorsim/ensemble/stacking.h"

#include <algorithm>
#include <stdexcept>

namespace doorsim::ensemble {

StackingMlp StackingMlp::train(const cv::Mat& inputs, const std::vector<int>& types, int hidden_layers,
                               std::uint64_t seed) {
  CV_Assert(inputs.type() == CV_32F && inputs.rows == static_cast<int>(types.size()) && inputs.rows > 0);
  if (hidden_layers < 1) throw std::invalid_argument("stacking MLP: at least one hidden layer");
  StackingMlp s;
  s.hidden_layers_ = hidden_layers;
  s.inputs_ = inputs.cols;
  cv::Mat layers(hidden_layers + 2, 1, CV_32S);
  layers.at<int>(0) = inputs.cols;
  for (int i = 1; i <= hidden_layers; ++i) layers.at<int>(i) = std::max(8, 2 * inputs.cols);
  layers.at<int>(hidden_layers + 1) = 3;
  cv::Mat targets(inputs.rows, 3, CV_32F, cv::Scalar(-1.0f));
  for (int i = 0; i < inputs.rows; ++i) targets.at<float>(i, types[i]) = 1.0f;
  // The initial weights come from OpenCV's thread-local RNG: seed it.
  cv::theRNG().state = seed ? seed : 1;
  s.mlp_ = cv::ml::ANN_MLP::create();
  s.mlp_->setLayerSizes(layers);
  s.mlp_->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 0, 0);  // LeCun's 1.7159·tanh(2x/3)
  s.mlp_->setTrainMethod(cv::ml::ANN_MLP::RPROP);
  s.mlp_->setTermCriteria({cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 300, 1e-5});
  s.mlp_->train(cv::ml::TrainData::create(inputs, cv::ml::ROW_SAMPLE, targets));
  return s;
}

cv::Mat StackingMlp::outputs(const cv::Mat& inputs) const {
  if (inputs.cols != inputs_) throw std::invalid_argument("stacking MLP: wrong number of inputs");
  cv::Mat out;
  mlp_->predict(inputs, out);
  return out;
}

void StackingMlp::write(cv::FileStorage& fs, const std::string& name) const {
  fs << name << "{" << "hidden_layers" << hidden_layers_ << "inputs" << inputs_ << "mlp" << "{";
  mlp_->write(fs);
  fs << "}" << "}";
}

StackingMlp StackingMlp::read(const cv::FileNode& node) {
  StackingMlp s;
  node["hidden_layers"] >> s.hidden_layers_;
  node["inputs"] >> s.inputs_;
  s.mlp_ = cv::ml::ANN_MLP::create();
  s.mlp_->read(node["mlp"]);
  const cv::Mat layers = s.mlp_->getLayerSizes();
  if (!s.mlp_->isTrained() || layers.total() != static_cast<std::size_t>(s.hidden_layers_ + 2) ||
      layers.at<int>(0) != s.inputs_ || layers.at<int>(static_cast<int>(layers.total()) - 1) != 3) {
    throw std::runtime_error("stacking MLP block is incomplete or inconsistent");
  }
  return s;
}

int argmax_type(const float* outputs, float* margin) {
  int best = 0;
  for (int t = 1; t < 3; ++t)
    if (outputs[t] > outputs[best]) best = t;
  if (margin) {
    float second = -1e30f;
    for (int t = 0; t < 3; ++t)
      if (t != best) second = std::max(second, outputs[t]);
    *margin = outputs[best] - second;
  }
  return best;
}

MultiClassResult evaluate_types(const std::vector<int>& truth, const std::vector<int>& predicted) {
  MultiClassResult r;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const int p = predicted[i] < 0 ? 0 : predicted[i];  // "unsure" counts as no handle
    r.confusion[truth[i]][p]++;
    for (int t = 0; t < 3; ++t) r.per_type[t].add(truth[i] == t, p == t);
  }
  for (int t = 0; t < 3; ++t) {
    r.per_type_metrics[t] = compute_metrics(r.per_type[t]);
    r.macro.ppv += r.per_type_metrics[t].ppv / 3;
    r.macro.tpr += r.per_type_metrics[t].tpr / 3;
    r.macro.acc += r.per_type_metrics[t].acc / 3;
    r.macro.f1 += r.per_type_metrics[t].f1 / 3;
    r.macro.f05 += r.per_type_metrics[t].f05 / 3;
    r.macro.single_class = r.macro.single_class || r.per_type_metrics[t].single_class;
  }
  return r;
}

}  // namespace doorsim::ensemble

#pragma once
// A small real ensemble for tests, trained in a second on drawn candidate-like images: Type 0
// thin vertical bars (casing edges), Type 1 blobs (knobs), Type 2 horizontal bars (levers).
#include <opencv2/imgproc.hpp>
#include <random>

#include "doorsim/ensemble/stacked_ensemble.h"

namespace doorsim::testing {

inline ensemble::LabelledSet synthetic_images(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ensemble::LabelledSet s;
  for (int i = 0; i < n; ++i) {
    cv::Mat img(150, 150, CV_8UC1, cv::Scalar(0));
    const int t = i % 3;
    const int cx = 60 + static_cast<int>(rng() % 30), cy = 60 + static_cast<int>(rng() % 30);
    if (t == 0) cv::rectangle(img, {cx, 0}, {cx + 6 + static_cast<int>(rng() % 8), 149}, cv::Scalar(255), cv::FILLED);
    if (t == 1) cv::circle(img, {cx, cy}, 12 + static_cast<int>(rng() % 8), cv::Scalar(255), cv::FILLED);
    if (t == 2) cv::rectangle(img, {cx - 40, cy - 5}, {cx + 20, cy + 5}, cv::Scalar(255), cv::FILLED);
    s.images.push_back(img);
    s.types.push_back(t);
    s.groups.push_back(i / 3);  // "scene variants" of three images, one of each type
  }
  return s;
}

inline ensemble::StackedEnsemble synthetic_ensemble(const std::string& manifest_hash = "cafe",
                                                    ensemble::StackedEnsemble::MarginBasis* basis = nullptr,
                                                    cv::Mat* stack_scores = nullptr) {
  const ensemble::LabelledSet train = synthetic_images(90, 1), stack = synthetic_images(60, 2);
  std::vector<ensemble::MemberSpec> specs;
  for (int t = 0; t < 3; ++t) specs.push_back({t, ensemble::FeatureKind::kCovariance, 0.85, *ensemble::classifier_from_name("KNN-3")});
  specs.push_back({1, ensemble::FeatureKind::kCovariance, 0.85, *ensemble::classifier_from_name("RT-7")});
  ensemble::MemberBank bank = ensemble::MemberBank::train(specs, train, 7);
  const cv::Mat scores = bank.scores(stack.images);
  ensemble::StackedEnsemble::Options o;
  o.hidden_layers = 1;
  o.folds = 3;
  o.min_precision = 0.95;
  if (stack_scores) *stack_scores = scores;
  return ensemble::StackedEnsemble::assemble(std::move(bank), stack, scores, o, manifest_hash, basis);
}

}  // namespace doorsim::testing

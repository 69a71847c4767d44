#pragma once
// One trained configuration in one file (cv::FileStorage YAML, gzip-compressed: *.yml.gz): the
// format version, the type it recognizes (one against the rest), the feature configuration, the
// normalization and PCA, the cv::ml classifier, and the hash of the training data's manifest.
// Loading checks all of it: a model from another feature configuration, a truncated or corrupted
// file, or a newer format is an InputError naming the file and what is wrong.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/features.h"
#include "doorsim/ensemble/pca_reduction.h"

namespace doorsim::ensemble {

constexpr int kModelFormatVersion = 1;

class TrainedModel {
 public:
  /// Fits the reduction and the classifier on all the given images (CV_8UC1) for `type`.
  static TrainedModel train(const std::vector<cv::Mat>& images, const std::vector<int>& types, int type,
                            FeatureKind feature, double retained_variance, const ClassifierSpec& spec,
                            std::uint64_t seed, const std::string& manifest_hash);
  /// 1 where an image shows `type()`, else 0.
  std::vector<int> predict(const std::vector<cv::Mat>& images) const;

  void save(const std::filesystem::path& file) const;
  static TrainedModel load(const std::filesystem::path& file);

  int type() const { return type_; }
  FeatureKind feature() const { return feature_; }
  const ClassifierSpec& classifier() const { return spec_; }
  const std::string& manifest_hash() const { return manifest_hash_; }
  double retained_variance() const { return reduction_.retained_variance(); }
  /// Bytes the model's matrices and classifier take when loaded (its uncompressed serialization).
  std::size_t memory_bytes() const;

 private:
  int type_ = 0;
  FeatureKind feature_ = FeatureKind::kCovariance;
  ClassifierSpec spec_;
  FeatureReduction reduction_;
  cv::Ptr<cv::ml::StatModel> model_;
  std::string manifest_hash_;
};

/// FNV-1a 64 of a file's bytes, as 16 hex digits ("" when unreadable).
std::string file_hash(const std::filesystem::path& file);

}  // namespace doorsim::ensemble

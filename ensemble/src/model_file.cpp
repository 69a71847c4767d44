#include "doorsim/ensemble/model_file.h"

#include <fmt/format.h>

#include <fstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/input_error.h"
#include "storage_text.h"

namespace doorsim::ensemble {
namespace {

void write_all(const TrainedModel& m, cv::FileStorage& fs, const FeatureReduction& reduction,
               const cv::Ptr<cv::ml::StatModel>& model) {
  fs << "format" << "doorsim.model" << "format_version" << kModelFormatVersion << "type" << m.type()
     << "feature" << to_string(m.feature()) << "feature_length" << feature_length(m.feature()) << "classifier"
     << m.classifier().name() << "manifest_hash" << m.manifest_hash();
  reduction.write(fs, "reduction");
  fs << "model" << "{";
  model->write(fs);
  fs << "}";
}

}  // namespace

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 0xcbf29ce484222325ull;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 0x100000001b3ull;
    }
  }
  return fmt::format("{:016x}", h);
}

TrainedModel TrainedModel::train(const std::vector<cv::Mat>& images, const std::vector<int>& types, int type,
                                 FeatureKind feature, double retained_variance, const ClassifierSpec& spec,
                                 std::uint64_t seed, const std::string& manifest_hash) {
  TrainedModel m;
  m.type_ = type;
  m.feature_ = feature;
  m.spec_ = spec;
  m.manifest_hash_ = manifest_hash;
  const cv::Mat X = feature_matrix(images, feature);
  m.reduction_ = FeatureReduction::fit(X, retained_variance);
  cv::Mat y(static_cast<int>(types.size()), 1, CV_32S);
  for (std::size_t i = 0; i < types.size(); ++i) y.at<int>(static_cast<int>(i)) = types[i] == type ? 1 : 0;
  m.model_ = BinaryClassifier::train(spec, m.reduction_.apply(X), y, seed).for_storage().model();
  return m;
}

std::vector<int> TrainedModel::predict(const std::vector<cv::Mat>& images) const {
  const cv::Mat s = classifier_scores(spec_.family, *model_, reduction_.apply(feature_matrix(images, feature_)));
  std::vector<int> out(images.size());
  for (std::size_t i = 0; i < images.size(); ++i) out[i] = s.at<float>(static_cast<int>(i)) > 0.0f ? 1 : 0;
  return out;
}

void TrainedModel::save(const std::filesystem::path& file) const {
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw std::runtime_error("cannot open for writing");
    write_all(*this, fs, reduction_, model_);
    fs.release();
  });
}

std::size_t TrainedModel::memory_bytes() const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  write_all(*this, fs, reduction_, model_);
  return fs.releaseAndGetString().size();
}

TrainedModel TrainedModel::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name, "", "", "no such model file");
  cv::FileStorage fs;
  const std::string text = read_storage_text(file, "model");
  try {
    if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY)) throw InputError(name, "", "", "not a readable model file");
  } catch (const cv::Exception& e) {
    throw InputError(name, "", "", "corrupted or truncated model file (" + e.err + ")");
  } catch (const std::exception& e) {  // OpenCV's parser lets std::length_error and std::bad_alloc out
    throw InputError(name, "", "", std::string("corrupted model file (") + e.what() + ")");
  }
  TrainedModel m;
  try {
    const std::string format = fs["format"].empty() ? "" : static_cast<std::string>(fs["format"]);
    if (format != "doorsim.model") throw InputError(name, "format", "'" + format + "'", "not a doorsim model file");
    const int version = static_cast<int>(fs["format_version"]);
    if (version > kModelFormatVersion) {
      throw InputError(name, "format_version", std::to_string(version),
                       "written by a newer doorsim (this one reads up to " + std::to_string(kModelFormatVersion) + ")");
    }
    m.type_ = static_cast<int>(fs["type"]);
    if (m.type_ < 0 || m.type_ > 2) throw InputError(name, "type", std::to_string(m.type_), "expected 0, 1 or 2");
    const std::string feature = static_cast<std::string>(fs["feature"]);
    const auto kind = feature_from_string(feature);
    if (!kind) throw InputError(name, "feature", "'" + feature + "'", "unknown feature");
    m.feature_ = *kind;
    const int length = static_cast<int>(fs["feature_length"]);
    if (length != feature_length(m.feature_)) {
      throw InputError(name, "feature_length", std::to_string(length),
                       "model from another feature configuration (this build's " + feature + " has " +
                           std::to_string(feature_length(m.feature_)) + " values)");
    }
    const std::string clf = static_cast<std::string>(fs["classifier"]);
    const auto spec = classifier_from_name(clf);
    if (!spec) throw InputError(name, "classifier", "'" + clf + "'", "unknown classifier");
    m.spec_ = *spec;
    m.manifest_hash_ = static_cast<std::string>(fs["manifest_hash"]);
    try {
      m.reduction_ = FeatureReduction::read(fs["reduction"]);
    } catch (const std::exception& e) {
      throw InputError(name, "reduction", "", e.what());
    }
    if (m.reduction_.input_dim() != length) {
      throw InputError(name, "reduction", std::to_string(m.reduction_.input_dim()) + " inputs",
                       "normalization does not match the feature length");
    }
    m.model_ = empty_classifier(m.spec_.family);
    m.model_->read(fs["model"]);
    if (!m.model_->isTrained()) throw InputError(name, "model", "", "classifier missing or incomplete");
  } catch (const cv::Exception& e) {
    throw InputError(name, "", "", "corrupted model file (" + e.err + ")");
  }
  return m;
}

}  // namespace doorsim::ensemble

// Writes the binary seed files of tests/fuzz/corpus/ that are not copies of repository files: small
// PCD clouds in PCL's three encodings, a trained model file and an ensemble file (plain YAML, so a
// fuzzer mutates the text rather than gzip bytes). Not built by default:
//   cmake --build build --target fuzz_make_seeds && build/tests/fuzz/fuzz_make_seeds tests/fuzz/corpus
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "doorsim/ensemble/model_file.h"
#include "synthetic_ensemble.h"

namespace fs = std::filesystem;
using namespace doorsim;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds CORPUS_DIR\n";
    return 2;
  }
  const fs::path corpus = argv[1];
  fs::create_directories(corpus / "pcd");
  fs::create_directories(corpus / "model_file");
  fs::create_directories(corpus / "ensemble_file");

  // An organized 8 x 6 XYZRGBA cloud with a NaN hole, as a camera's.
  pcl::PointCloud<pcl::PointXYZRGBA> organized(8, 6);
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 8; ++u) {
      auto& p = organized.at(u, v);
      p.x = 0.01f * (u - 4);
      p.y = 0.01f * (v - 3);
      p.z = 1.0f + 0.001f * u;
      p.r = static_cast<std::uint8_t>(30 * u), p.g = static_cast<std::uint8_t>(40 * v), p.b = 7, p.a = 255;
    }
  organized.at(2, 2).x = organized.at(2, 2).y = organized.at(2, 2).z = std::nanf("");
  organized.is_dense = false;
  pcl::io::savePCDFileASCII((corpus / "pcd" / "organized_ascii.pcd").string(), organized);
  pcl::io::savePCDFileBinary((corpus / "pcd" / "organized_binary.pcd").string(), organized);
  pcl::io::savePCDFileBinaryCompressed((corpus / "pcd" / "organized_compressed.pcd").string(), organized);
  // An unorganized XYZ cloud (no colour), as a filtered one.
  pcl::PointCloud<pcl::PointXYZ> points;
  for (int i = 0; i < 10; ++i) points.push_back(pcl::PointXYZ(0.1f * i, -0.05f * i, 1.5f));
  pcl::io::savePCDFileBinary((corpus / "pcd" / "unorganized_xyz.pcd").string(), points);

  // A model file: a small random-trees configuration.
  const ensemble::LabelledSet train = testing::synthetic_images(30, 3);
  const ensemble::TrainedModel m = ensemble::TrainedModel::train(
      train.images, train.types, 1, ensemble::FeatureKind::kCovariance, 0.5, *ensemble::classifier_from_name("RT-7"), 1, "cafe");
  m.save(corpus / "model_file" / "rt7_cov.yml");
  // An ensemble file: the tests' synthetic ensemble.
  testing::synthetic_ensemble().save(corpus / "ensemble_file" / "synthetic.yml");
  std::cout << "seeds written under " << corpus << "\n";
  return 0;
}

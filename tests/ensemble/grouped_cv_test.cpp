// Cross-validation by scene variant: whole groups to folds, stratified as far as the groups
// allow, and why it matters — near-copies on both sides of a fold inflate the estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include "doorsim/ensemble/cross_validation.h"

namespace doorsim::ensemble {
namespace {

// Scene-variant-like groups: 5 … 40 rows, mostly Type 0 with a few handles of one type.
void variant_groups(int n_groups, std::uint64_t seed, std::vector<int>& labels, std::vector<int>& groups) {
  std::mt19937_64 rng(seed);
  for (int g = 0; g < n_groups; ++g) {
    const int size = 5 + static_cast<int>(rng() % 36);
    const int handle_type = 1 + static_cast<int>(rng() % 2);
    for (int i = 0; i < size; ++i) {
      labels.push_back(rng() % 4 == 0 ? handle_type : 0);
      groups.push_back(1000 + 7 * g);  // any ids
    }
  }
}

TEST(GroupedFolds, NoGroupOnBothSidesBalancedAndDeterministic) {
  std::vector<int> labels, groups;
  variant_groups(80, 3, labels, groups);
  const int k = 10;
  const std::vector<int> fold = grouped_stratified_folds(labels, groups, k, 5);
  ASSERT_EQ(fold.size(), labels.size());
  std::map<int, std::set<int>> folds_of_group;
  std::vector<std::map<int, int>> per_fold(k);
  std::map<int, int> total;
  for (std::size_t i = 0; i < fold.size(); ++i) {
    ASSERT_GE(fold[i], 0);
    ASSERT_LT(fold[i], k);
    folds_of_group[groups[i]].insert(fold[i]);
    per_fold[fold[i]][labels[i]]++;
    total[labels[i]]++;
  }
  for (const auto& [g, f] : folds_of_group) EXPECT_EQ(f.size(), 1u) << "group " << g << " in " << f.size() << " folds";
  // Every class's share of every fold near 1/k: the groups are 5–40 rows, so within a few
  // points (a round-robin of single rows would give ±1 row).
  for (int f = 0; f < k; ++f) {
    for (const auto& [c, n] : total) {
      const double share = static_cast<double>(per_fold[f][c]) / n;
      EXPECT_NEAR(share, 1.0 / k, 0.04) << "fold " << f << " class " << c << ": " << per_fold[f][c] << " of " << n;
    }
  }
  EXPECT_EQ(fold, grouped_stratified_folds(labels, groups, k, 5));
  EXPECT_NE(fold, grouped_stratified_folds(labels, groups, k, 6));  // the seed matters (the order of equal groups)
  // The cv::Mat form agrees.
  cv::Mat m(static_cast<int>(labels.size()), 1, CV_32S);
  for (std::size_t i = 0; i < labels.size(); ++i) m.at<int>(static_cast<int>(i)) = labels[i];
  EXPECT_EQ(fold, grouped_stratified_folds(m, groups, k, 5));
  // Without groups every row is its own: plain stratification, each class within one row of even.
  const std::vector<int> single = grouped_stratified_folds(labels, {}, k, 5);
  std::vector<std::map<int, int>> per_single(k);
  for (std::size_t i = 0; i < single.size(); ++i) per_single[single[i]][labels[i]]++;
  for (int f = 0; f < k; ++f)
    for (const auto& [c, n] : total) EXPECT_LE(std::abs(per_single[f][c] - n / static_cast<double>(k)), 1.0);
  // Fewer groups than folds: an error, not an empty fold.
  EXPECT_THROW(grouped_stratified_folds(std::vector<int>{0, 1, 0, 1}, std::vector<int>{1, 1, 2, 2}, 3, 1), std::invalid_argument);
}

TEST(GroupedFolds, UngroupedCrossValidationIsInflatedByNearCopies) {
  // 60 groups (scene variants), each of 3 prototypes (views of its fixtures) with 8 near-copies
  // each (σ = 0.02 around a prototype drawn from N(0, 1) in 10 dimensions). A prototype's label
  // depends on its first coordinate only through heavy noise, so what generalizes to a new group
  // is weak; what a near-copy in the training part gives away is the label itself.
  std::mt19937_64 rng(17);
  std::normal_distribution<float> n01;
  const int groups_n = 60, protos = 3, copies = 8, dims = 10;
  cv::Mat X(groups_n * protos * copies, dims, CV_32F), y(X.rows, 1, CV_32S);
  std::vector<int> groups;
  int row = 0;
  for (int g = 0; g < groups_n; ++g) {
    for (int p = 0; p < protos; ++p) {
      std::vector<float> center(dims);
      for (auto& v : center) v = n01(rng);
      const int label = center[0] + 1.5f * n01(rng) > 0.0f ? 1 : 0;
      for (int c = 0; c < copies; ++c, ++row) {
        for (int d = 0; d < dims; ++d) X.at<float>(row, d) = center[d] + 0.02f * n01(rng);
        y.at<int>(row) = label;
        groups.push_back(g);
      }
    }
  }
  const auto knn = *classifier_from_name("KNN-3");
  const CvResult grouped = cross_validate(X, y, groups, 1.0, knn, 5, 3);
  const CvResult ungrouped = cross_validate(X, y, {}, 1.0, knn, 5, 3);
  std::cout << "kNN-3, 5-fold: accuracy grouped " << grouped.mean.acc << " ungrouped " << ungrouped.mean.acc
            << "; F0.5 grouped " << grouped.mean.f05 << " ungrouped " << ungrouped.mean.f05 << "\n";
  // Ungrouped, a sample's two nearest neighbours are its own near-copies: almost always right.
  EXPECT_GT(ungrouped.mean.acc, 0.97);
  EXPECT_GT(ungrouped.mean.f05, 0.97);
  // Grouped, the classifier has to generalize to unseen variants, and the estimate says so.
  EXPECT_LT(grouped.mean.acc, 0.8);
  EXPECT_LT(grouped.mean.f05, ungrouped.mean.f05 - 0.15);
}

}  // namespace
}  // namespace doorsim::ensemble

// Margins per candidate kind (KindMargins): solid clusters and reflective holes make different
// errors, so each kind may get its own margin.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/stacked_ensemble.h"
#include "synthetic_ensemble.h"

namespace doorsim::ensemble {
namespace {

namespace fs = std::filesystem;

// Type 1 answers: 300 solid ones, all right, margins 1.0 down to 0.1; 60 holes, margins 2.0 down
// to 0.2, two of them wrong (two scenes' look-alikes) at 1.5 and 1.2. Each row its own scene.
struct Answers {
  cv::Mat outputs;
  std::vector<int> truth;
  std::vector<bool> specular;
};
Answers solid_clean_holes_dirty() {
  Answers a;
  const int solid = 300, holes = 60;
  a.outputs.create(solid + holes, 3, CV_32F);
  for (int i = 0; i < solid + holes; ++i) {
    const bool hole = i >= solid;
    const float margin = hole ? 2.0f - 1.8f * static_cast<float>(i - solid) / (holes - 1)
                              : 1.0f - 0.9f * static_cast<float>(i) / (solid - 1);
    a.outputs.at<float>(i, 0) = 0.5f - margin;
    a.outputs.at<float>(i, 1) = 0.5f;
    a.outputs.at<float>(i, 2) = -3.0f;  // below Type 0 for every margin used here
    a.specular.push_back(hole);
    a.truth.push_back(1);
  }
  // The hole answers nearest 1.5 and 1.2 are wrong.
  for (float wrong : {1.5f, 1.2f}) {
    int best = solid;
    for (int i = solid; i < solid + holes; ++i)
      if (std::abs(0.5f - a.outputs.at<float>(i, 0) - wrong) < std::abs(0.5f - a.outputs.at<float>(best, 0) - wrong)) best = i;
    a.truth[static_cast<std::size_t>(best)] = 0;
  }
  return a;
}

int accepted_wrong(const std::vector<Decision>& d, const std::vector<int>& truth) {
  int n = 0;
  for (std::size_t i = 0; i < d.size(); ++i) n += d[i].is_handle() && d[i].type != truth[i];
  return n;
}
int accepted(const std::vector<Decision>& d) {
  int n = 0;
  for (const Decision& x : d) n += x.is_handle();
  return n;
}

TEST(KindMargins, SeparateHoldsEachKindToThePrecisionOnItsOwn) {
  const Answers a = solid_clean_holes_dirty();
  // One margin for both: 358 of 360 right over the whole set (0.9944), and without either wrong
  // scene 358 / 359 = 0.9972 >= 0.995 with 359 answers left: everything is accepted, both
  // errors included.
  const auto joint = choose_reject_margins(a.outputs, a.truth, 0.995);
  EXPECT_NEAR(joint[1], 0.1f, 1e-4f);
  EXPECT_EQ(accepted_wrong(decide(a.outputs, joint), a.truth), 2);
  // Each kind on its own: the solids hold it down to their lowest answer; the 60 holes are too
  // few to excuse a scene (200 needed at 0.995), so their margin goes above the higher error.
  const auto k = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kSeparate);
  EXPECT_NEAR(k[0][1], 0.1f, 1e-4f);
  EXPECT_GT(k[1][1], 1.5f);
  EXPECT_TRUE(std::isinf(k[0][2]) && std::isinf(k[1][2]));  // no Type 2 answer at all: never accepted
  const auto d = decide(a.outputs, k, a.specular);
  EXPECT_EQ(accepted_wrong(d, a.truth), 0);
  EXPECT_EQ(accepted(d), 300 + 16);  // every solid, and the holes above the first error
  // kNone is the one margin, for both kinds.
  const auto none = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kNone);
  EXPECT_EQ(none[0], joint);
  EXPECT_EQ(none[1], joint);
}

TEST(KindMargins, SharedAcceptsTheMostAnswersThePrecisionOfBothKindsAllows) {
  Answers a = solid_clean_holes_dirty();
  // A third wrong hole (at 0.4): three errors among 360; one scene left out, 357 / 359 = 0.9944 <
  // 0.995. One margin must stop above the lowest error of the three.
  for (std::size_t i = 300; i < a.truth.size(); ++i)
    if (std::abs(0.5f - a.outputs.at<float>(static_cast<int>(i), 0) - 0.4f) < 0.015f) a.truth[i] = 0;  // one row: the answers lie 0.03 apart
  const auto joint = choose_reject_margins(a.outputs, a.truth, 0.995);
  const int joint_accepted = accepted(decide(a.outputs, joint));
  const auto k = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kShared);
  const auto d = decide(a.outputs, k, a.specular);
  // Per kind, chosen together: every solid answer, and the holes down to just above the lowest error.
  EXPECT_NEAR(k[0][1], 0.1f, 1e-4f);
  EXPECT_GT(k[1][1], 0.4f);
  EXPECT_LT(k[1][1], 1.2f);
  EXPECT_GE(accepted(d), joint_accepted);
  EXPECT_EQ(accepted_wrong(d, a.truth), 2);
  // The same rows as separate margins would give hold the precision too, but accept fewer.
  const auto separate = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kSeparate);
  EXPECT_LT(accepted(decide(a.outputs, separate, a.specular)), accepted(d));
  EXPECT_THROW(choose_kind_margins(a.outputs, a.truth, {true}, 0.995, KindMargins::kShared), std::invalid_argument);
  // Stricter: per kind the larger of the one margin and the kind's own. The solids' own margin
  // (0.1) is below the one margin, which they keep; the holes' own is above it, which they take.
  const auto stricter = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kStricter);
  EXPECT_GT(joint[1], 0.4f);
  EXPECT_EQ(stricter[0][1], joint[1]);
  EXPECT_EQ(stricter[1][1], separate[1][1]);
  EXPECT_GT(separate[1][1], joint[1]);
  EXPECT_LE(accepted(decide(a.outputs, stricter, a.specular)), joint_accepted);
  EXPECT_EQ(accepted_wrong(decide(a.outputs, stricter, a.specular), a.truth), 0);
}

// Significant: a kind is held back only where its answers at the one margin are significantly
// less precise than asked (a one-sided exact binomial test at 5%).
TEST(KindMargins, SignificantHoldsBackOnlyAKindWhoseErrorsAreUnlikelyAtThePrecision) {
  Answers a = solid_clean_holes_dirty();
  // Two wrong holes among the 60 accepted at the one margin (0.1): at precision 0.995, two or more
  // errors in 60 has probability 0.037 < 0.05. Held back, as stricter would: the holes' own margin.
  const auto one = choose_reject_margins(a.outputs, a.truth, 0.995);
  const auto sig = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kSignificant);
  const auto stricter = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kStricter);
  EXPECT_EQ(sig[0][1], one[1]);
  EXPECT_EQ(sig[1][1], stricter[1][1]);
  EXPECT_GT(sig[1][1], 1.5f);
  // One wrong hole (the one at 1.2 made right): one or more errors in 60 has probability 0.26. Not
  // significant: the holes keep the one margin, where stricter still holds them above the error.
  for (std::size_t i = 300; i < a.truth.size(); ++i)
    if (a.truth[i] == 0 && std::abs(0.5f - a.outputs.at<float>(static_cast<int>(i), 0) - 1.2f) < 0.015f) a.truth[i] = 1;
  const auto one1 = choose_reject_margins(a.outputs, a.truth, 0.995);
  const auto sig1 = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kSignificant);
  const auto stricter1 = choose_kind_margins(a.outputs, a.truth, a.specular, 0.995, KindMargins::kStricter);
  EXPECT_EQ(sig1[1][1], one1[1]);
  EXPECT_EQ(sig1[0][1], one1[1]);
  EXPECT_GT(stricter1[1][1], 1.5f);
  EXPECT_EQ(accepted_wrong(decide(a.outputs, sig1, a.specular), a.truth), 1);
}

// The file keeps the rule and the six margins (format version 3; without kind margins the file is
// version 2, as before), and an ensemble with kind margins needs each candidate's kind.
TEST(KindMargins, TheFileKeepsThemAndAnEnsembleWithThemNeedsTheKinds) {
  const LabelledSet train = testing::synthetic_images(60, 1);
  LabelledSet stack = testing::synthetic_images(60, 2), test = testing::synthetic_images(30, 3);
  for (LabelledSet* s : {&stack, &test}) {
    s->sizes = cv::Mat(static_cast<int>(s->types.size()), kSizeInputs, CV_32F);
    for (int i = 0; i < s->sizes.rows; ++i) size_inputs_row(i % 2 == 1, 0.05, 0.05, 0.05, 0.07, s->sizes.ptr<float>(i));
  }
  std::vector<MemberSpec> specs;
  for (int t = 0; t < 3; ++t) specs.push_back({t, FeatureKind::kCovariance, 0.85, *classifier_from_name("KNN-3")});
  const MemberBank bank = MemberBank::train(specs, train, 7);
  StackedEnsemble::Options o;
  o.hidden_layers = 1;
  o.folds = 3;
  o.min_precision = 0.9;
  const StackedEnsemble plain = StackedEnsemble::assemble(bank, stack, bank.scores(stack.images), o, "cafe");
  o.kind_margins = KindMargins::kSeparate;
  const StackedEnsemble by_kind = StackedEnsemble::assemble(bank, stack, bank.scores(stack.images), o, "cafe");
  EXPECT_FALSE(plain.needs_sizes());
  EXPECT_TRUE(by_kind.needs_sizes());
  EXPECT_EQ(by_kind.kind_rule(), KindMargins::kSeparate);
  for (int t = 1; t < 3; ++t) EXPECT_EQ(by_kind.margins()[t], std::max(by_kind.kind_margins()[0][t], by_kind.kind_margins()[1][t]));
  EXPECT_THROW(by_kind.classify(test.images), std::invalid_argument);
  const fs::path dir = fs::temp_directory_path() / "doorsim_kind_margins";
  fs::create_directories(dir);
  const auto version_of = [](const fs::path& f) {
    cv::FileStorage fs(f.string(), cv::FileStorage::READ);
    return static_cast<int>(fs["format_version"]);
  };
  plain.save(dir / "plain.yml");
  by_kind.save(dir / "by_kind.yml");
  EXPECT_EQ(version_of(dir / "plain.yml"), 2);
  EXPECT_EQ(version_of(dir / "by_kind.yml"), 3);
  const StackedEnsemble back = StackedEnsemble::load(dir / "by_kind.yml");
  EXPECT_EQ(back.kind_rule(), KindMargins::kSeparate);
  EXPECT_EQ(back.kind_margins(), by_kind.kind_margins());
  const auto before = by_kind.classify(test.images, test.sizes), after = back.classify(test.images, test.sizes);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(before[i].accepted, after[i].accepted);
  // A damaged rule or margin list: an InputError naming the key.
  std::stringstream text;
  text << std::ifstream(dir / "by_kind.yml").rdbuf();
  // The entry `key` (its line and any indented continuation lines) replaced by `entry`.
  const auto damaged = [&](const std::string& key, const std::string& entry) {
    std::string s = text.str();
    const auto at = s.find("\n" + key + ":");
    EXPECT_NE(at, std::string::npos) << key;
    if (at != std::string::npos) {
      std::size_t end = s.find('\n', at + 1);
      while (end != std::string::npos && end + 1 < s.size() && s[end + 1] == ' ') end = s.find('\n', end + 1);
      s.replace(at + 1, end - at - 1, entry);
    }
    std::ofstream(dir / "damaged.yml") << s;
    try {
      StackedEnsemble::load(dir / "damaged.yml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(damaged("kind_margins_rule", "kind_margins_rule: sideways").find("kind_margins_rule = 'sideways'"), std::string::npos);
  EXPECT_NE(damaged("kind_margins", "kind_margins: [ 1., 2. ]").find("kind_margins = 2 values"), std::string::npos);
  EXPECT_NE(damaged("kind_margins", "kind_margins: [ 1., 2., 1., 1., -1., 1. ]").find("kind_margins = -1"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace doorsim::ensemble

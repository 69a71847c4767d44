#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>
#include <tbb/global_control.h>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/model_file.h"
#include "doorsim/ensemble/stacked_ensemble.h"
#include "file_bytes.h"
#include "fuzz_findings.h"
#include "synthetic_ensemble.h"

namespace doorsim::ensemble {
namespace {

namespace fs = std::filesystem;

// Six noisy member scores, two per type, each an independent noisy vote for its type: the best a
// single member can do is limited by its own noise; combining both of a type's votes (and the
// others' votes against) is better.
void score_problem(int n, std::uint64_t seed, cv::Mat& X, std::vector<int>& types) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.9f);
  X.create(n, 6, CV_32F);
  types.resize(n);
  for (int i = 0; i < n; ++i) {
    types[i] = i % 3;
    for (int m = 0; m < 6; ++m) X.at<float>(i, m) = std::tanh((m / 2 == types[i] ? 0.8f : -0.8f) + noise(rng));
  }
}

TEST(Stacking, BeatsOrMatchesTheBestSingleMember) {
  cv::Mat X, Xt;
  std::vector<int> y, yt;
  score_problem(600, 1, X, y);
  score_problem(600, 2, Xt, yt);
  double best_member = 0;
  for (int m = 0; m < 6; ++m) {
    Confusion c;
    for (int i = 0; i < Xt.rows; ++i) c.add(yt[i] == m / 2, Xt.at<float>(i, m) > 0);
    best_member = std::max(best_member, compute_metrics(c).f05);
  }
  const StackingMlp mlp = StackingMlp::train(X, y, 2, 3);
  const cv::Mat o = mlp.outputs(Xt);
  std::vector<int> pred;
  for (int i = 0; i < o.rows; ++i) pred.push_back(argmax_type(o.ptr<float>(i)));
  const double stacked = evaluate_types(yt, pred).macro.f05;
  EXPECT_GE(stacked, best_member) << "stacked " << stacked << " best member " << best_member;
  EXPECT_GT(best_member, 0.6);  // the members are informative, the problem not trivial
  EXPECT_LT(best_member, 0.95);
  // Deterministic from the seed.
  EXPECT_EQ(cv::norm(o, StackingMlp::train(X, y, 2, 3).outputs(Xt), cv::NORM_INF), 0.0);
}

TEST(RejectOption, TheMarginSitsHalfwayBetweenTheLastAnswerKeptAndTheFirstExcluded) {
  // Type 1 answers with margins 2.0, 1.8 (right), 1.0 (wrong), 0.6 (right); Type 2: 1.5, 0.9
  // (right), nothing wrong; one Type 0 answer.
  const float rows[][3] = {{-1.0f, 1.0f, -1.0f}, {-0.8f, 1.0f, -1.0f}, {0.0f, 1.0f, -1.0f}, {0.4f, 1.0f, -1.0f},
                           {-1.0f, -0.5f, 1.0f}, {-1.0f, 0.1f, 1.0f},  {1.0f, -1.0f, -1.0f}};
  const cv::Mat outputs(7, 3, CV_32F, const_cast<float*>(&rows[0][0]));
  const std::vector<int> truth = {1, 1, 0, 1, 2, 2, 0};
  const auto m = choose_reject_margins(outputs, truth, 0.995);
  EXPECT_EQ(m[0], 0.0f);
  EXPECT_FLOAT_EQ(m[1], 1.4f);  // between 1.8 (kept) and 1.0 (the error): every threshold there gives precision 1
  EXPECT_FLOAT_EQ(m[2], 0.9f);  // no error: the lowest answer
  const auto d = decide(outputs, m);
  EXPECT_TRUE(d[1].is_handle());
  EXPECT_FALSE(d[2].accepted);
  EXPECT_FALSE(d[3].accepted);  // right, but below the error
  EXPECT_TRUE(d[5].is_handle());
  // The error's Type 1 answer is vetoed outside the ensemble (the geometry check): it no longer
  // constrains the margin, and nothing is wrong among the rest.
  std::vector<std::array<bool, 3>> vetoed(7, {false, false, false});
  vetoed[2][1] = true;
  EXPECT_FLOAT_EQ(choose_reject_margins(outputs, truth, 0.995, vetoed)[1], 0.6f);
  EXPECT_FLOAT_EQ(choose_reject_margins(outputs, truth, 0.995, vetoed)[2], 0.9f);
  // A precision it cannot reach from the top: never a handle.
  const std::vector<int> wrong_first = {0, 1, 0, 1, 2, 2, 0};
  EXPECT_TRUE(std::isinf(choose_reject_margins(outputs, wrong_first, 0.995)[1]));
}

// A towel bar answered Type 2 with the highest margin, on a door whose knob (nearer the edge) is
// answered Type 1: `run` turns the bar "unsure" (one handle per door), so with one_handle_margins
// it neither needs nor constrains the Type 2 margin. A competitor another check vetoes, a Type 0
// answer and an answer alone on its door claim nothing; a tie goes to the larger margin.
TEST(RejectOption, AnAnswerANearerHandleTakesTheDoorFromDoesNotSetTheMargin) {
  const float rows[][3] = {
      {-1.0f, 0.5f, -1.0f},  // 0: door 0, 7 cm from the edge, Type 1 (the knob)
      {-1.0f, -1.0f, 1.5f},  // 1: door 0, 28 cm, Type 2 margin 2.5, wrong (the towel bar)
      {-1.0f, -1.0f, 1.4f},  // 2: door 1 alone, Type 2 margin 2.4, right
      {-1.0f, -1.0f, 0.0f},  // 3: door 2, 5 cm, Type 2, vetoed by the geometry check
      {-1.0f, -1.0f, 1.0f},  // 4: door 2, 20 cm, Type 2 margin 2.0, right
      {1.0f, -1.0f, -1.0f},  // 5: door 3, 1 cm, Type 0
      {-1.0f, 0.9f, -1.0f},  // 6: door 3, 30 cm, Type 1 margin 1.9, right
      {-1.0f, 0.2f, -1.0f},  // 7: door 4, 10 cm, Type 1 margin 1.2
      {-1.0f, 0.4f, -1.0f},  // 8: door 4, 10 cm, Type 1 margin 1.4: the tie's winner
  };
  const cv::Mat outputs(9, 3, CV_32F, const_cast<float*>(&rows[0][0]));
  LabelledSet set;
  set.types = {1, 0, 2, 0, 2, 0, 1, 1, 1};
  set.vetoed.assign(9, {false, false, false});
  set.vetoed[3][2] = true;
  const auto before = choose_reject_margins(outputs, set.types, 0.995, set.vetoed);
  EXPECT_GT(before[2], 2.5f);  // nothing above the bar: no Type 2 is accepted
  // Without the doors recorded (an older manifest), nothing changes.
  EXPECT_EQ(with_one_handle_vetoes(outputs, set), set.vetoed);
  set.doors = {0, 0, 1, 2, 2, 3, 3, 4, 4};
  set.edge_m = {0.07, 0.28, 0.30, 0.05, 0.20, 0.01, 0.30, 0.10, 0.10};
  const auto vetoed = with_one_handle_vetoes(outputs, set);
  const std::vector<bool> expected = {false, true, false, true, false, false, false, true, false};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(vetoed[i][2] && vetoed[i][1], expected[i] && i != 3) << i;
  EXPECT_TRUE(vetoed[3][2]);   // still vetoed, as before
  EXPECT_FALSE(vetoed[3][1]);  // … and only for its own type
  const auto after = choose_reject_margins(outputs, set.types, 0.995, vetoed);
  EXPECT_FLOAT_EQ(after[2], 2.0f);  // every Type 2 answer left is right: the lowest
}

TEST(RejectOption, OneConfidentErrorDoesNotMakeATypeUnreachable) {
  // 300 right Type 2 answers, margins 1.0 down to 0.4, and one wrong answer above them all. The
  // whole accepted set holds 0.995 (300 / 301 = 0.9967); requiring it of every threshold above,
  // as until session 8, made Type 2 unreachable from that one image.
  const int n = 301;
  cv::Mat outputs(n, 3, CV_32F);
  std::vector<int> truth(n, 2);
  for (int i = 0; i < n; ++i) {
    const float margin = i == 0 ? 1.5f : 1.0f - 0.6f * static_cast<float>(i - 1) / (n - 2);
    outputs.at<float>(i, 0) = -1.0f;
    outputs.at<float>(i, 1) = 0.5f - margin;
    outputs.at<float>(i, 2) = 0.5f;
  }
  truth[0] = 0;
  const auto m = choose_reject_margins(outputs, truth, 0.995);
  EXPECT_TRUE(std::isfinite(m[2]));
  EXPECT_NEAR(m[2], 0.4f, 1e-4f);  // every answer accepted: the lowest one
  int accepted = 0, correct = 0;
  const auto decisions = decide(outputs, m);
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (decisions[i].is_handle()) ++accepted, correct += truth[i] == decisions[i].type;
  EXPECT_EQ(accepted, n);
  EXPECT_GE(static_cast<double>(correct) / accepted, 0.995);
  // Two errors on top: 299 / 301 = 0.9934. Without either one (each image its own scene), 299 /
  // 300 = 0.9967 on 300 answers, enough to show 0.995: one image does not decide (session 18).
  truth[1] = 0;
  const auto m2 = choose_reject_margins(outputs, truth, 0.995);
  EXPECT_NEAR(m2[2], 0.4f, 1e-4f);
  // Three: 298 / 300 = 0.9933 without any one of them: no threshold holds 0.995.
  truth[2] = 0;
  EXPECT_TRUE(std::isinf(choose_reject_margins(outputs, truth, 0.995)[2]));
  // … unless two of the three are one scene's (one look-alike in two views): without that scene,
  // 298 / 299 = 0.9967.
  std::vector<int> scene(n);
  for (int i = 0; i < n; ++i) scene[static_cast<std::size_t>(i)] = i;
  scene[1] = scene[0];
  EXPECT_NEAR(choose_reject_margins(outputs, truth, 0.995, {}, scene)[2], 0.4f, 1e-4f);
}

// A scene left out needs 1 / (1 − p) answers left to show p: near the top, where fewer answers lie,
// an error is never excused. 30 right Type 1 answers, one wrong above them all; p = 0.95 asks for
// 20 answers left. Without the error, 30 / 30 on 30 answers: everything accepted. With p = 0.98
// (50 needed), the 30 left cannot show it and 30 / 31 = 0.968 < 0.98: never accepted.
TEST(RejectOption, ASceneIsLeftOutOnlyWhereEnoughAnswersRemain) {
  const int n = 31;
  cv::Mat outputs(n, 3, CV_32F);
  std::vector<int> truth(n, 1);
  for (int i = 0; i < n; ++i) {
    const float margin = i == 0 ? 1.9f : 1.5f - 0.03f * static_cast<float>(i);
    outputs.at<float>(i, 0) = -1.0f;
    outputs.at<float>(i, 1) = 0.5f;
    outputs.at<float>(i, 2) = 0.5f - margin;
  }
  truth[0] = 2;
  EXPECT_NEAR(choose_reject_margins(outputs, truth, 0.95)[1], 1.5f - 0.03f * 30, 1e-5f);
  EXPECT_TRUE(std::isinf(choose_reject_margins(outputs, truth, 0.98)[1]));
}

TEST(RejectOption, NeverLetsABelowThresholdAnswerThrough) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<float> u(-1.7f, 1.7f);
  cv::Mat outputs(2000, 3, CV_32F);
  std::vector<int> truth(outputs.rows);
  for (int i = 0; i < outputs.rows; ++i) {
    for (int t = 0; t < 3; ++t) outputs.at<float>(i, t) = u(rng);
    truth[i] = static_cast<int>(rng() % 3);
    // The truth is more likely where the output is high and the margin wide.
    if (rng() % 2) truth[i] = argmax_type(outputs.ptr<float>(i));
  }
  const auto margins = choose_reject_margins(outputs, truth, 0.9);
  EXPECT_EQ(margins[0], 0.0f);
  for (int t = 1; t < 3; ++t) EXPECT_GT(margins[t], 0.0f);
  const auto decisions = decide(outputs, margins);
  int accepted[3] = {}, correct[3] = {};
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    const Decision& d = decisions[i];
    if (d.type != 0 && d.margin < margins[d.type]) {
      EXPECT_FALSE(d.accepted) << i;
      EXPECT_FALSE(d.is_handle()) << i;
      EXPECT_EQ(d.label(), "unsure");
    }
    if (d.is_handle()) accepted[d.type]++, correct[d.type] += truth[i] == d.type;
  }
  // On the data it was chosen on, the operating point holds its precision, without at most the
  // one scene (here one image) the rule leaves out.
  for (int t = 1; t < 3; ++t) {
    ASSERT_GT(accepted[t], 1);
    EXPECT_GE(static_cast<double>(correct[t]) / (accepted[t] - (correct[t] < accepted[t] ? 1 : 0)), 0.9);
  }
  // Pure noise cannot reach a precision of 1: nothing is accepted.
  for (auto& v : truth) v = (v + 1) % 3;
  const auto impossible = choose_reject_margins(outputs, truth, 1.0);
  for (const Decision& d : decide(outputs, impossible)) EXPECT_FALSE(d.is_handle());
}

LabelledSet images(int n, std::uint64_t seed) { return testing::synthetic_images(n, seed); }
StackedEnsemble small_ensemble() { return testing::synthetic_ensemble(); }

std::string error_of(const fs::path& p) {
  try {
    StackedEnsemble::load(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EnsembleFile, RoundTripClassifiesIdentically) {
  const StackedEnsemble e = small_ensemble();
  const LabelledSet test = images(45, 3);
  const auto before = e.classify(test.images);
  int correct = 0;
  for (std::size_t i = 0; i < before.size(); ++i) correct += before[i].type == test.types[i];
  EXPECT_GT(correct, 40);  // bars, blobs and casing edges: far above chance
  const fs::path file = fs::temp_directory_path() / "doorsim_ensemble_roundtrip.yml.gz";
  e.save(file);
  const StackedEnsemble back = StackedEnsemble::load(file);
  const auto after = back.classify(test.images);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(after[i].type, before[i].type);
    EXPECT_EQ(after[i].accepted, before[i].accepted);
    for (int t = 0; t < 3; ++t) EXPECT_FLOAT_EQ(after[i].outputs[t], before[i].outputs[t]);
  }
  EXPECT_EQ(back.margins(), e.margins());
  EXPECT_EQ(back.manifest_hash(), "cafe");
  EXPECT_EQ(back.members().specs().size(), 4u);
  EXPECT_GT(back.memory_bytes(), 0u);
  fs::remove(file);
}

namespace {
// The size- and edge-input tests' stacking: three COV KNN-3 members trained on `train`, their
// scores on `stack`, and small options (one hidden layer, 3 folds, precision 0.95).
struct NoiseStacking {
  MemberBank bank;
  cv::Mat scores;
  StackedEnsemble::Options options;
};
NoiseStacking noise_stacking(const LabelledSet& train, const LabelledSet& stack) {
  std::vector<MemberSpec> specs;
  for (int t = 0; t < 3; ++t) specs.push_back({t, FeatureKind::kCovariance, 0.85, *classifier_from_name("KNN-3")});
  NoiseStacking n{MemberBank::train(specs, train, 7), {}, {}};
  n.scores = n.bank.scores(stack.images);
  n.options.hidden_layers = 1;
  n.options.folds = 3;
  n.options.min_precision = 0.95;
  return n;
}

// How many of `test`'s images the ensemble answers with their true type.
int correct_answers(const StackedEnsemble& e, const LabelledSet& test) {
  const auto d = e.classify(test.images, test.sizes);
  int n = 0;
  for (std::size_t i = 0; i < d.size(); ++i) n += d[i].type == test.types[i];
  return n;
}
}  // namespace

// Where the images cannot tell the types apart (here: noise, alike for every type), the candidates'
// sizes can: an ensemble with size_inputs separates them, one without cannot. The file keeps the
// setting, and an ensemble with it refuses to classify without sizes.
TEST(StackedEnsemble, SizeInputsSeparateWhatTheImagesCannot) {
  const auto same_images = [](int n, std::uint64_t seed) {
    LabelledSet s = testing::synthetic_images(n, seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jitter(0.8, 1.2);
    s.sizes = cv::Mat(n, kSizeInputs, CV_32F);
    for (int i = 0; i < n; ++i) {
      cv::randu(s.images[i], cv::Scalar(0), cv::Scalar(256));  // cv::theRNG: the same on every run of the test
      const int t = s.types[i];  // casing strips 30 cm tall; knobs 6 cm round; levers 14 cm wide
      const double w = (t == 0 ? 0.02 : t == 1 ? 0.06 : 0.14) * jitter(rng), h = (t == 0 ? 0.30 : t == 1 ? 0.06 : 0.02) * jitter(rng);
      size_inputs_row(false, w, h, 0.06 * jitter(rng), 0.1, s.sizes.ptr<float>(i));
    }
    return s;
  };
  cv::theRNG().state = 2026;
  const LabelledSet train = same_images(90, 1), stack = same_images(90, 2), test = same_images(60, 3);
  const NoiseStacking n = noise_stacking(train, stack);
  const MemberBank& bank = n.bank;
  const cv::Mat& scores = n.scores;
  StackedEnsemble::Options o = n.options;
  const auto correct = [&](const StackedEnsemble& e) { return correct_answers(e, test); };
  const StackedEnsemble without = StackedEnsemble::assemble(bank, stack, scores, o, "cafe");
  o.size_inputs = true;
  const StackedEnsemble with = StackedEnsemble::assemble(bank, stack, scores, o, "cafe");
  EXPECT_FALSE(without.size_inputs());
  EXPECT_TRUE(with.size_inputs());
  EXPECT_LE(correct(without), 35);  // noise: about a third right
  EXPECT_GE(correct(with), 57);
  EXPECT_THROW(with.classify(test.images), std::invalid_argument);
  const fs::path file = fs::temp_directory_path() / "doorsim_ensemble_sizes.yml.gz";
  with.save(file);
  const StackedEnsemble back = StackedEnsemble::load(file);
  EXPECT_TRUE(back.size_inputs());
  EXPECT_EQ(correct(back), correct(with));
  fs::remove(file);
  // Sizes are clamped to 50 cm, in tenths of a metre; a hole is +1; no door edge found is 5.
  float row[kSizeInputs];
  size_inputs_row(true, 0.05, 2.0, 0.0, std::numeric_limits<double>::quiet_NaN(), row);
  EXPECT_FLOAT_EQ(row[0], 1.0f);
  EXPECT_FLOAT_EQ(row[1], 0.5f);
  EXPECT_FLOAT_EQ(row[2], 5.0f);
  EXPECT_FLOAT_EQ(row[3], 0.0f);
  EXPECT_FLOAT_EQ(row[4], 5.0f);
  size_inputs_row(false, 0.05, 0.05, 0.05, 0.07, row);
  EXPECT_FLOAT_EQ(row[4], 0.7f);
}

// With `edge_input` the MLPs also read the sizes' fifth column, the door-edge distance: here the
// images are noise and the sizes the same for every type, and only the distance to the door's
// edge tells a knob at its backset (7 cm) from a lever's grip (13 cm) and a fitting mid-leaf
// (30 cm). Without it the sizes say nothing; the file keeps it (size_inputs: 2), and a value the
// format does not know is refused.
TEST(StackedEnsemble, TheEdgeInputSeparatesWhatTheSizesCannot) {
  const auto same_sizes = [](int n, std::uint64_t seed) {
    LabelledSet s = testing::synthetic_images(n, seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jitter(0.85, 1.15);
    s.sizes = cv::Mat(n, kSizeInputs, CV_32F);
    for (int i = 0; i < n; ++i) {
      cv::randu(s.images[i], cv::Scalar(0), cv::Scalar(256));
      const int t = s.types[i];
      const double edge_m = (t == 0 ? 0.30 : t == 1 ? 0.07 : 0.13) * jitter(rng);
      size_inputs_row(false, 0.06 * jitter(rng), 0.04 * jitter(rng), 0.06 * jitter(rng), edge_m, s.sizes.ptr<float>(i));
    }
    return s;
  };
  cv::theRNG().state = 2026;
  const LabelledSet train = same_sizes(90, 1), stack = same_sizes(90, 2), test = same_sizes(60, 3);
  const NoiseStacking n = noise_stacking(train, stack);
  const MemberBank& bank = n.bank;
  const cv::Mat& scores = n.scores;
  StackedEnsemble::Options o = n.options;
  o.size_inputs = true;
  const auto correct = [&](const StackedEnsemble& e) { return correct_answers(e, test); };
  const StackedEnsemble sizes_only = StackedEnsemble::assemble(bank, stack, scores, o, "cafe");
  o.edge_input = true;
  const StackedEnsemble with = StackedEnsemble::assemble(bank, stack, scores, o, "cafe");
  EXPECT_FALSE(sizes_only.edge_input());
  EXPECT_TRUE(with.edge_input());
  EXPECT_LE(correct(sizes_only), 35);  // noise: about a third right
  EXPECT_GE(correct(with), 54);  // nine in ten
  const fs::path file = fs::temp_directory_path() / "doorsim_ensemble_edge.yml.gz";
  with.save(file);
  const StackedEnsemble back = StackedEnsemble::load(file);
  EXPECT_TRUE(back.size_inputs());
  EXPECT_TRUE(back.edge_input());
  EXPECT_EQ(correct(back), correct(with));
  // An edge input without the sizes is not an ensemble the options describe.
  o.size_inputs = false;
  EXPECT_THROW(StackedEnsemble::assemble(bank, stack, scores, o, "cafe"), std::invalid_argument);
  fs::remove(file);
}

// Members of the height image (HOGH) see what the shadow image cannot: here every shadow image is
// the same noise, and only the height images tell a knob's dome from a lever's bar. The file keeps
// what the members read; classifying such an ensemble on shadow images alone is an error.
TEST(StackedEnsemble, HeightMembersSeparateWhatTheShadowImagesCannot) {
  const auto with_heights = [](int n, std::uint64_t seed) {
    LabelledSet s = testing::synthetic_images(n, seed);
    for (int i = 0; i < n; ++i) {
      cv::Mat shadow(150, 150, CV_8UC1);
      cv::randu(shadow, cv::Scalar(0), cv::Scalar(256));  // cv::theRNG: the same on every run of the test
      s.images[i] = candidate_channels(shadow, s.images[i]);  // the drawn shape as the height image
    }
    return s;
  };
  cv::theRNG().state = 2027;
  const LabelledSet train = with_heights(90, 1), stack = with_heights(90, 2), test = with_heights(60, 3);
  const auto specs_of = [](FeatureKind f) {
    std::vector<MemberSpec> specs;
    for (int t = 0; t < 3; ++t) specs.push_back({t, f, 0.85, *classifier_from_name("SVM-LIN")});
    return specs;
  };
  StackedEnsemble::Options o;
  o.hidden_layers = 1;
  o.folds = 3;
  o.min_precision = 0.95;
  const auto build = [&](FeatureKind f) {
    MemberBank bank = MemberBank::train(specs_of(f), train, 7);
    const cv::Mat scores = bank.scores(stack.images);
    return StackedEnsemble::assemble(std::move(bank), stack, scores, o, "cafe");
  };
  const auto correct = [&](const StackedEnsemble& e) {
    const auto d = e.classify(test.images);
    int n = 0;
    for (std::size_t i = 0; i < d.size(); ++i) n += d[i].type == test.types[i];
    return n;
  };
  const StackedEnsemble shadow = build(FeatureKind::kHog), height = build(FeatureKind::kHeightHog);
  EXPECT_FALSE(shadow.needs_height());
  EXPECT_TRUE(height.needs_height());
  EXPECT_LE(correct(shadow), 35);  // noise: about a third right
  EXPECT_GE(correct(height), 50);  // at least 57 of 60 when written
  std::vector<cv::Mat> shadows;
  for (const cv::Mat& m : test.images) {
    cv::Mat first;
    cv::extractChannel(m, first, 0);
    shadows.push_back(first);
  }
  EXPECT_THROW(height.classify(shadows), std::invalid_argument);
  const fs::path file = fs::temp_directory_path() / "doorsim_ensemble_height.yml.gz";
  height.save(file);
  const StackedEnsemble back = StackedEnsemble::load(file);
  EXPECT_TRUE(back.needs_height());
  EXPECT_EQ(back.members().specs()[1].id(), "T1-HOGH-85-SVM-LIN");
  EXPECT_EQ(correct(back), correct(height));
  fs::remove(file);
}

// The bank fits its PCAs (one per feature and retained variance) side by side, one per core: the
// members score every image the same as a bank fitted on one thread.
TEST(MemberBank, TheSameMembersOnOneThreadOrMany) {
  LabelledSet train = testing::synthetic_images(60, 11);
  for (cv::Mat& m : train.images) m = candidate_channels(m, 255 - m);
  const std::vector<MemberSpec> specs = {{0, FeatureKind::kHog, 0.85, *classifier_from_name("SVM-LIN")},
                                         {1, FeatureKind::kHeightHog, 0.85, *classifier_from_name("SVM-LIN")},
                                         {2, FeatureKind::kCovariance, 0.75, *classifier_from_name("SVM-LIN")},
                                         {1, FeatureKind::kHog, 0.75, *classifier_from_name("SVM-LIN")}};
  cv::Mat alone;
  {
    tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    alone = MemberBank::train(specs, train, 5).scores(train.images);
  }
  const cv::Mat many = MemberBank::train(specs, train, 5).scores(train.images);
  ASSERT_EQ(alone.size(), many.size());
  EXPECT_EQ(cv::norm(alone, many, cv::NORM_INF), 0.0);
}

// The evaluation says what holds each margin up: the wrong answers ranked highest, with the right
// answers above each; vetoed answers are left out, as the margins leave them.
TEST(StackedEnsemble, TheMarginReportListsTheWrongAnswersRankedHighest) {
  const StackedEnsemble e = testing::synthetic_ensemble();
  StackedEnsemble::MarginBasis basis;
  basis.out_of_fold = (cv::Mat_<float>(5, 3) << -1, 1, -1,   // Type 1, margin 2, right
                       0.5, 1, -1,                           // Type 1, margin 0.5, wrong (a Type 0)
                       -1, 1.5, -1,                          // Type 1, margin 2.5, wrong, but vetoed
                       -1, 1.5, -1.2,                        // Type 1, margin 2.5, right
                       -1, -1, 1);                           // Type 2, margin 2, wrong (a Type 1)
  LabelledSet stack;
  stack.types = {1, 0, 0, 1, 1};
  stack.vetoed = {{false, false, false}, {false, false, false}, {false, true, false}, {false, false, false}, {false, false, false}};
  const std::string md = margin_basis_markdown(e, basis, stack, {"a.png", "b.png", "c.png", "d.png", "e.png"});
  EXPECT_NE(md.find("| 3 | 0.500 | 2 | b.png | 0 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("c.png"), std::string::npos) << md;  // vetoed
  EXPECT_NE(md.find("| 1 | 2.000 | 0 | e.png | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("of 3 answers"), std::string::npos) << md;  // Type 1: the vetoed one left out
}

TEST(StackedEnsemble, TheMarginsAreChosenOnTheModelsThatClassify) {
  // Each stacking image's margin-defining outputs come from a fold MLP that did not train on it,
  // and that fold MLP is one of the shipped ones: the run-time output is the fold MLPs' average.
  StackedEnsemble::MarginBasis basis;
  cv::Mat scores;
  const StackedEnsemble e = testing::synthetic_ensemble("cafe", &basis, &scores);
  const LabelledSet stack = images(60, 2);
  ASSERT_EQ(e.mlps().size(), 3u);  // one per fold
  ASSERT_EQ(basis.out_of_fold.rows, scores.rows);
  // The folds keep the "scene variants" whole, and each fold MLP never saw its own fold.
  std::map<int, std::set<int>> folds_of;
  for (int i = 0; i < scores.rows; ++i) folds_of[stack.groups[i]].insert(basis.folds[i]);
  for (const auto& [g, f] : folds_of) EXPECT_EQ(f.size(), 1u) << g;
  for (int i = 0; i < scores.rows; ++i) {
    const cv::Mat o = e.mlps()[basis.folds[i]].outputs(scores.row(i));
    for (int t = 0; t < 3; ++t) EXPECT_EQ(o.at<float>(0, t), basis.out_of_fold.at<float>(i, t)) << i;
  }
  EXPECT_EQ(e.margins(), choose_reject_margins(basis.out_of_fold, stack.types, 0.95));
  // What classifies is the average of those same MLPs, in the file as in memory.
  cv::Mat mean(scores.rows, 3, CV_32F, cv::Scalar(0));
  for (const auto& m : e.mlps()) mean += m.outputs(scores);
  mean /= 3.0;
  EXPECT_EQ(cv::norm(mean, e.outputs(scores), cv::NORM_INF), 0.0);
  const auto d = e.classify_scores(scores);
  for (int i = 0; i < scores.rows; ++i)
    for (int t = 0; t < 3; ++t) EXPECT_EQ(d[i].outputs[t], mean.at<float>(i, t));
  const fs::path file = fs::temp_directory_path() / "doorsim_ensemble_folds.yml.gz";
  e.save(file);
  const StackedEnsemble back = StackedEnsemble::load(file);
  ASSERT_EQ(back.mlps().size(), 3u);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(cv::norm(back.mlps()[f].outputs(scores), e.mlps()[f].outputs(scores), cv::NORM_INF), 0.0);
  fs::remove(file);
}

// Noisy member scores (score_problem) for 120 stacking images in groups of three, so that the
// MLPs do not all saturate alike; 4 folds, one hidden layer, precision 0.95.
struct NoisyStack {
  MemberBank bank;
  cv::Mat scores;
  LabelledSet stack;
  StackedEnsemble::Options options;
};

NoisyStack noisy_stack() {
  NoisyStack p;
  std::vector<MemberSpec> specs;
  for (int m = 0; m < 6; ++m) specs.push_back({m / 2, FeatureKind::kCovariance, 0.85, *classifier_from_name("KNN-3")});
  p.bank = MemberBank::train(specs, testing::synthetic_images(90, 1), 7);
  score_problem(120, 5, p.scores, p.stack.types);
  for (int i = 0; i < p.scores.rows; ++i) p.stack.groups.push_back(i / 3);
  p.options.hidden_layers = 1;
  p.options.folds = 4;
  p.options.min_precision = 0.95;
  return p;
}

// nested_margins: the shipped fold MLPs are the same, only what the margins are chosen on
// changes — each image's output averaged over the k − 1 inner MLPs that never saw it, which
// is what an average of MLPs gives on an image none of them saw.
TEST(StackedEnsemble, NestedMarginsAreChosenOnAveragesOfMlpsThatNeverSawTheImage) {
  const NoisyStack p = noisy_stack();
  const MemberBank& bank = p.bank;
  const cv::Mat& scores = p.scores;
  const LabelledSet& stack = p.stack;
  StackedEnsemble::Options o = p.options;
  StackedEnsemble::MarginBasis single, nested;
  const StackedEnsemble plain = StackedEnsemble::assemble(bank, stack, scores, o, "cafe", &single);
  o.nested_margins = true;
  const StackedEnsemble e = StackedEnsemble::assemble(bank, stack, scores, o, "cafe", &nested);
  ASSERT_EQ(e.mlps().size(), 4u);
  EXPECT_EQ(cv::norm(e.outputs(scores), plain.outputs(scores), cv::NORM_INF), 0.0);  // the same shipped model
  EXPECT_EQ(nested.folds, single.folds);
  EXPECT_GT(cv::norm(nested.out_of_fold, single.out_of_fold, cv::NORM_INF), 0.0);  // other outputs …
  EXPECT_EQ(e.margins(), choose_reject_margins(nested.out_of_fold, stack.types, 0.95));  // … the margins' basis
  // Each image's nested output is an average of three MLPs, none of them a shipped one: not
  // what the MLP of its fold answers.
  int differ = 0;
  for (int i = 0; i < scores.rows; ++i) {
    const cv::Mat own = e.mlps()[nested.folds[i]].outputs(scores.row(i));
    differ += cv::norm(own, nested.out_of_fold.row(i), cv::NORM_INF) > 1e-6;
  }
  EXPECT_EQ(differ, scores.rows);
}

// repeats: the cross-fitting on R partitions; the first is a single cross-fitting's, bit for bit;
// the file ships all R × k MLPs; each image's margin basis is the average, over the partitions,
// of the MLP of its fold in each — R MLPs, none of which saw it.
TEST(StackedEnsemble, RepeatedCrossFittingAveragesPartitionsThatNeverSawTheImage) {
  const NoisyStack p = noisy_stack();
  const MemberBank& bank = p.bank;
  const cv::Mat& scores = p.scores;
  const LabelledSet& stack = p.stack;
  StackedEnsemble::Options o = p.options;
  o.seed = 11;
  StackedEnsemble::MarginBasis single, repeated;
  const StackedEnsemble one = StackedEnsemble::assemble(bank, stack, scores, o, "cafe", &single);
  o.repeats = 3;
  const StackedEnsemble e = StackedEnsemble::assemble(bank, stack, scores, o, "cafe", &repeated);
  ASSERT_EQ(e.mlps().size(), 12u);
  for (int f = 0; f < 4; ++f)  // the first partition is the single cross-fitting's
    EXPECT_EQ(cv::norm(e.mlps()[f].outputs(scores), one.mlps()[f].outputs(scores), cv::NORM_INF), 0.0) << f;
  EXPECT_EQ(repeated.folds, single.folds);
  std::vector<std::vector<int>> partitions;
  for (int r = 0; r < 3; ++r) partitions.push_back(grouped_stratified_folds(stack.types, stack.groups, 4, 11 + 7919ULL * r));
  EXPECT_EQ(partitions[0], single.folds);
  EXPECT_NE(partitions[1], partitions[0]);  // another partition, so other MLPs score each image
  for (int i = 0; i < scores.rows; ++i) {
    cv::Mat mean(1, 3, CV_32F, cv::Scalar(0));
    for (int r = 0; r < 3; ++r) mean += e.mlps()[static_cast<std::size_t>(r) * 4 + partitions[r][i]].outputs(scores.row(i));
    mean /= 3.0;
    EXPECT_LT(cv::norm(mean, repeated.out_of_fold.row(i), cv::NORM_INF), 1e-6) << i;
  }
  EXPECT_EQ(e.margins(), choose_reject_margins(repeated.out_of_fold, stack.types, 0.95));
  cv::Mat all(scores.rows, 3, CV_32F, cv::Scalar(0));  // what classifies: all twelve, averaged
  for (const auto& m : e.mlps()) all += m.outputs(scores);
  all /= 12.0;
  EXPECT_LT(cv::norm(all, e.outputs(scores), cv::NORM_INF), 1e-6);
  const fs::path file = fs::temp_directory_path() / "doorsim_ensemble_repeats.yml.gz";
  e.save(file);
  EXPECT_EQ(cv::norm(StackedEnsemble::load(file).outputs(scores), e.outputs(scores), cv::NORM_INF), 0.0);
  fs::remove(file);
}

TEST(EnsembleFile, VerifiesTheDatasetItWasBuiltFrom) {
  const fs::path manifest = fs::temp_directory_path() / "doorsim_ens_manifest.csv";
  std::ofstream(manifest) << "image,split,label,scene,family,variant\nval/type0/a.png,val,type0,s,f,0\n";
  const std::string hash = file_hash(manifest);
  const fs::path file = fs::temp_directory_path() / "doorsim_ens_hash.yml.gz";
  testing::synthetic_ensemble(hash).save(file);
  EXPECT_NO_THROW(StackedEnsemble::load(file, manifest));
  EXPECT_NO_THROW(StackedEnsemble::load(file).verify_dataset(manifest));
  // Another dataset: an InputError naming the ensemble file and both hashes.
  std::ofstream(manifest, std::ios::app) << "val/type1/b.png,val,type1,s,f,1\n";
  const std::string other = file_hash(manifest);
  ASSERT_NE(other, hash);
  std::string message;
  try {
    StackedEnsemble::load(file, manifest);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_NE(message.find(hash), std::string::npos) << message;
  EXPECT_NE(message.find(other), std::string::npos) << message;
  EXPECT_NE(message.find(manifest.string()), std::string::npos) << message;
  EXPECT_THROW(StackedEnsemble::load(file).verify_dataset(manifest), InputError);
  EXPECT_THROW(StackedEnsemble::load(file, fs::temp_directory_path() / "doorsim_no_manifest.csv"), InputError);
  fs::remove(file);
  fs::remove(manifest);
}

// The configuration's hash travels with the file; a file without one (before session 32) reads
// as before, with none; one that is not text is damage, named by its key.
TEST(EnsembleFile, KeepsTheHashOfItsConfiguration) {
  const fs::path file = fs::temp_directory_path() / "doorsim_ens_config_hash.yml.gz";
  StackedEnsemble e = testing::synthetic_ensemble("cafe");
  e.save(file);
  EXPECT_EQ(StackedEnsemble::load(file).config_hash(), "");
  e.set_config_hash("5c801cd68e7f389e");
  e.save(file);
  EXPECT_EQ(StackedEnsemble::load(file).config_hash(), "5c801cd68e7f389e");
  // The same file as text, its hash a list.
  const fs::path text = fs::temp_directory_path() / "doorsim_ens_config_hash_not_text.yml";
  e.save(text);
  std::string yaml = testing::file_bytes(text);
  const std::string key = "config_hash: \"5c801cd68e7f389e\"";
  ASSERT_NE(yaml.find(key), std::string::npos);
  yaml.replace(yaml.find(key), key.size(), "config_hash: [ 1, 2 ]");
  std::ofstream(text, std::ios::trunc) << yaml;
  std::string message;
  try {
    StackedEnsemble::load(text);
  } catch (const InputError& x) {
    message = x.what();
  }
  EXPECT_NE(message.find(text.string() + ": config_hash"), std::string::npos) << message;
  fs::remove(text);
  fs::remove(file);
}

TEST(EnsembleFile, BadFilesAreRejectedWithTheirReason) {
  const StackedEnsemble e = small_ensemble();
  const fs::path plain = fs::temp_directory_path() / "doorsim_ensemble_plain.yml";
  e.save(plain);
  std::stringstream ss;
  ss << std::ifstream(plain).rdbuf();
  const std::string text = ss.str();
  const auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    const fs::path p = fs::temp_directory_path() / name;
    std::ofstream(p) << t;
    return p;
  };
  EXPECT_NE(error_of(fs::temp_directory_path() / "doorsim_no_such.yml.gz").find("no such ensemble file"), std::string::npos);
  EXPECT_NE(error_of(variant("doorsim_ens_newer.yml", "format_version: 2", "format_version: 7")).find("format_version"),
            std::string::npos);
  EXPECT_NE(error_of(variant("doorsim_ens_feature.yml", "feature_length: 1296", "feature_length: 1000"))
                .find("another feature configuration"),
            std::string::npos);
  EXPECT_NE(error_of(variant("doorsim_ens_format.yml", "doorsim.ensemble", "doorsim.model")).find("not a doorsim ensemble"),
            std::string::npos);
  EXPECT_NE(error_of(variant("doorsim_ens_clf.yml", "classifier: KNN-3", "classifier: NB-1")).find("unknown classifier"),
            std::string::npos);
  EXPECT_NE(error_of(variant("doorsim_ens_solver.yml", "reductions:", "pca_solver: fast\nreductions:")).find("pca_solver: 'fast'"),
            std::string::npos);
  EXPECT_EQ(StackedEnsemble::load(variant("doorsim_ens_leading.yml", "reductions:", "pca_solver: leading\nreductions:"))
                .members()
                .pca_solver(),
            PcaSolver::kLeading);
  EXPECT_EQ(e.members().pca_solver(), PcaSolver::kExact);
  EXPECT_EQ(text.find("pca_solver"), std::string::npos);  // exact fits: the file as before the key
  // size_inputs: 0, 1 or 2 (with the door-edge distance); the MLPs' input count must be what it says.
  EXPECT_NE(error_of(variant("doorsim_ens_sizes3.yml", "size_inputs: 0", "size_inputs: 3")).find("size_inputs = 3"),
            std::string::npos);
  EXPECT_NE(error_of(variant("doorsim_ens_sizes2.yml", "size_inputs: 0", "size_inputs: 2")).find("size and edge distance"),
            std::string::npos);
  {
    const fs::path p = fs::temp_directory_path() / "doorsim_ens_truncated.yml";
    std::ofstream(p) << text.substr(0, text.size() / 2);
    EXPECT_FALSE(error_of(p).empty());
  }
  {
    const fs::path p = fs::temp_directory_path() / "doorsim_ens_garbage.yml.gz";
    std::ofstream(p) << "\x1f\x8b not really gzip";
    EXPECT_FALSE(error_of(p).empty());
  }
  fs::remove(plain);
}

// Inputs tests/fuzz found: OpenCV's YAML reader hangs on some, and allocates gigabytes for a
// matrix whose size is damaged in another; all are input errors before OpenCV sees them.
TEST(StackedEnsemble, DamagedFilesFromTheFuzzerAreInputErrors) {
  const fs::path corpus = fs::path(DOORSIM_TEST_DATA_DIR) / ".." / "fuzz" / "corpus" / "ensemble_file";
  const auto message = [](const fs::path& p) {
    try {
      StackedEnsemble::load(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Every finding kept in the corpus (OpenCV hangs among them) is an input error.
  const auto findings = testing::fuzz_findings(corpus);
  for (const auto& f : findings) EXPECT_NE(message(f), "") << f;
  EXPECT_GE(findings.size(), 9u);
  // yaml-cpp reads this one as a map; OpenCV's root ends at the `-}` line and the `-` after it hangs.
  EXPECT_NE(message(corpus / "finding-opencv-root-indented-hang.yml").find("line 2 =    -{e:"), std::string::npos)
      << message(corpus / "finding-opencv-root-indented-hang.yml");
  EXPECT_NE(message(corpus / "finding-opencv-base64-count-only-hang.yml").find("names no element type"), std::string::npos)
      << message(corpus / "finding-opencv-base64-count-only-hang.yml");
  EXPECT_NE(message(corpus / "finding-opencv-top-level-scalar-hang.yml").find("not a map"), std::string::npos)
      << message(corpus / "finding-opencv-top-level-scalar-hang.yml");
  EXPECT_NE(message(corpus / "finding-matrix-claims-gigabytes.yml").find("cols"), std::string::npos) << message(corpus / "finding-matrix-claims-gigabytes.yml");
  EXPECT_NE(message(corpus / "finding-seed-1e300.yml").find("seed"), std::string::npos);
  EXPECT_EQ(message(corpus / "synthetic.yml"), "");
}

}  // namespace
}  // namespace doorsim::ensemble

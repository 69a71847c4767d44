// The safety operating point: per handle type (and, with a kind rule, per candidate kind) the
// margin an answer needs to be accepted, chosen on out-of-fold outputs for a precision.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "doorsim/core/rate_stats.h"
#include "doorsim/ensemble/stacked_ensemble.h"

namespace doorsim::ensemble {
namespace {

struct Answer {
  float margin;
  bool correct;
  int group;
};

// The answers of type t, highest margin first (a check outside the ensemble vetoes some: they
// neither need nor constrain a margin). `kind`: -1 every row, else only rows of that kind.
std::vector<Answer> answers_of_type(const cv::Mat& outputs, const std::vector<int>& types, int t,
                                    const std::vector<std::array<bool, 3>>& vetoed, const std::vector<int>& groups,
                                    const std::vector<bool>& specular, int kind) {
  std::vector<Answer> answers;
  for (int i = 0; i < outputs.rows; ++i) {
    const auto row = static_cast<std::size_t>(i);
    if (kind >= 0 && static_cast<int>(specular[row]) != kind) continue;
    float m = 0;
    if (argmax_type(outputs.ptr<float>(i), &m) != t) continue;
    if (!vetoed.empty() && vetoed[row][t]) continue;
    answers.push_back({m, types[row] == t, groups.empty() ? i : groups[row]});
  }
  std::stable_sort(answers.begin(), answers.end(), [](const Answer& a, const Answer& b) { return a.margin > b.margin; });
  return answers;
}

// Leaving a scene out needs the answers left to be able to show the precision: 1 / (1 − p) of
// them (200 at 0.995), so a handful of answers near the top is never excused an error.
std::size_t min_left_for(double min_precision) {
  return min_precision < 1.0 ? static_cast<std::size_t>(std::ceil(1.0 / (1.0 - min_precision) - 1e-9))
                             : std::numeric_limits<std::size_t>::max();
}

// The precision of a set of accepted answers as the margins measure it: that of the whole set,
// or of the set without the one scene variant (group) that costs it most, where enough answers
// are left to show the precision asked for.
class HeldPrecision {
 public:
  explicit HeldPrecision(double min_precision) : min_left_(min_left_for(min_precision)) {}
  void add(const Answer& a) {
    ++n_;
    correct_ += a.correct;
    auto& g = by_group_[a.group];
    ++g.first;
    g.second += a.correct;
    if (!a.correct) wrong_groups_.insert(a.group);
  }
  std::size_t size() const { return n_; }
  std::size_t correct() const { return correct_; }
  double precision() const {
    if (n_ == 0) return 1.0;
    double p = static_cast<double>(correct_) / static_cast<double>(n_);
    for (int w : wrong_groups_) {
      const auto& [n_g, right_g] = by_group_.at(w);
      if (n_ - n_g < min_left_) continue;  // too few answers left to show the precision asked for
      p = std::max(p, static_cast<double>(correct_ - right_g) / static_cast<double>(n_ - n_g));
    }
    return p;
  }

 private:
  std::size_t min_left_;
  std::size_t n_ = 0, correct_ = 0;
  std::map<int, std::pair<std::size_t, std::size_t>> by_group_;  // answers, right ones
  std::set<int> wrong_groups_;
};

// Whether accepting the first `k` answers is a threshold: ties enter together.
bool is_cut(const std::vector<Answer>& a, std::size_t k) {
  return k == 0 || k == a.size() || a[k - 1].margin != a[k].margin;
}

// The margin that accepts the first `kept` answers: halfway between the last kept and the first
// excluded (every threshold between them gives the same precision on this split, so the margin
// is as far from the excluded answer as from the accepted one); infinite when none is kept.
float margin_keeping(const std::vector<Answer>& a, std::size_t kept) {
  if (kept == 0) return std::numeric_limits<float>::infinity();
  if (kept == a.size()) return a[kept - 1].margin;
  const float above = a[kept - 1].margin, below = a[kept].margin;
  const float chosen = 0.5f * (above + below);
  return chosen > below ? chosen : above;  // adjacent floats: no value between them
}

// The lowest threshold at which the answers accepted (those at or above it) hold the precision.
float margin_for(const std::vector<Answer>& answers, double min_precision) {
  HeldPrecision held(min_precision);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    held.add(answers[i]);
    if (is_cut(answers, i + 1) && held.precision() >= min_precision) kept = i + 1;
  }
  return margin_keeping(answers, kept);
}

// Two thresholds, one per kind, chosen together: the most answers accepted (then the most right
// ones, then the fewest solid ones) whose precision, both kinds together, holds.
std::array<float, 2> shared_margins(const std::vector<Answer>& solid, const std::vector<Answer>& specular,
                                    double min_precision) {
  std::size_t best_i = 0, best_j = 0, best_n = 0, best_right = 0;
  for (std::size_t i = 0; i <= solid.size(); ++i) {
    if (!is_cut(solid, i)) continue;
    HeldPrecision held(min_precision);
    for (std::size_t k = 0; k < i; ++k) held.add(solid[k]);
    for (std::size_t j = 0; j <= specular.size(); ++j) {
      if (j > 0) held.add(specular[j - 1]);
      if (!is_cut(specular, j) || held.precision() < min_precision) continue;
      if (held.size() > best_n || (held.size() == best_n && held.correct() > best_right)) {
        best_i = i, best_j = j, best_n = held.size(), best_right = held.correct();
      }
    }
  }
  return {margin_keeping(solid, best_i), margin_keeping(specular, best_j)};
}

// Whether the answers at or above `margin` are significantly less precise than `min_precision`:
// as few right ones as these would be rarer than 1 in 20 at that precision.
bool significantly_imprecise(const std::vector<Answer>& answers, float margin, double min_precision) {
  std::size_t n = 0, right = 0;
  for (const Answer& a : answers) {
    if (a.margin < margin) break;
    ++n;
    right += a.correct;
  }
  return n > 0 && core::binomial_cdf(static_cast<int>(right), static_cast<int>(n), min_precision) < 0.05;
}

}  // namespace

std::string to_string(KindMargins k) {
  switch (k) {
    case KindMargins::kSeparate: return "separate";
    case KindMargins::kShared: return "shared";
    case KindMargins::kStricter: return "stricter";
    case KindMargins::kSignificant: return "significant";
    default: return "none";
  }
}

std::optional<KindMargins> kind_margins_from_string(const std::string& s) {
  if (s == "none") return KindMargins::kNone;
  if (s == "separate") return KindMargins::kSeparate;
  if (s == "shared") return KindMargins::kShared;
  if (s == "stricter") return KindMargins::kStricter;
  if (s == "significant") return KindMargins::kSignificant;
  return std::nullopt;
}

std::array<float, 3> choose_reject_margins(const cv::Mat& outputs, const std::vector<int>& types, double min_precision,
                                           const std::vector<std::array<bool, 3>>& vetoed, const std::vector<int>& groups) {
  // The margin is the lowest threshold at which the answers accepted (those at or above it) have
  // the precision asked for: the precision a run sees is that of the whole accepted set. (Until
  // session 8 every threshold above had to hold it too, so one confident error at the top made
  // the precision unreachable and the type was never accepted: recall 0 from one image.)
  // Since session 18 the precision is the one the accepted set has without the one scene
  // variant (group) that costs it most: a look-alike seen in several views of one scene gives
  // several confident wrong answers together, and with 0.995 asked for, the first of them near
  // the top of the ranking held the margin above all but 19 of 560 answers (docs/ENSEMBLE.md).
  // One scene, or one image, no longer decides; two do.
  std::array<float, 3> margins = {0.0f, 0.0f, 0.0f};
  for (int t = 1; t < 3; ++t) margins[t] = margin_for(answers_of_type(outputs, types, t, vetoed, groups, {}, -1), min_precision);
  return margins;
}

std::array<std::array<float, 3>, 2> choose_kind_margins(const cv::Mat& outputs, const std::vector<int>& types,
                                                        const std::vector<bool>& specular, double min_precision,
                                                        KindMargins rule, const std::vector<std::array<bool, 3>>& vetoed,
                                                        const std::vector<int>& groups) {
  if (rule == KindMargins::kNone) {
    const std::array<float, 3> m = choose_reject_margins(outputs, types, min_precision, vetoed, groups);
    return {m, m};
  }
  if (specular.size() != static_cast<std::size_t>(outputs.rows)) {
    throw std::invalid_argument("kind margins: every row needs its candidate kind");
  }
  std::array<std::array<float, 3>, 2> margins{};
  for (int t = 1; t < 3; ++t) {
    const std::vector<Answer> solid = answers_of_type(outputs, types, t, vetoed, groups, specular, 0);
    const std::vector<Answer> hole = answers_of_type(outputs, types, t, vetoed, groups, specular, 1);
    if (rule == KindMargins::kSeparate || rule == KindMargins::kStricter || rule == KindMargins::kSignificant) {
      margins[0][t] = margin_for(solid, min_precision);
      margins[1][t] = margin_for(hole, min_precision);
      if (rule != KindMargins::kSeparate) {
        const float one = margin_for(answers_of_type(outputs, types, t, vetoed, groups, {}, -1), min_precision);
        const bool hold[2] = {rule == KindMargins::kStricter || significantly_imprecise(solid, one, min_precision),
                              rule == KindMargins::kStricter || significantly_imprecise(hole, one, min_precision)};
        for (int k = 0; k < 2; ++k) margins[k][t] = hold[k] ? std::max(margins[k][t], one) : one;
      }
    } else {
      const std::array<float, 2> m = shared_margins(solid, hole, min_precision);
      margins[0][t] = m[0];
      margins[1][t] = m[1];
    }
  }
  return margins;
}

std::vector<Decision> decide(const cv::Mat& outputs, const std::array<float, 3>& margins) {
  return decide(outputs, {margins, margins}, std::vector<bool>(static_cast<std::size_t>(outputs.rows), false));
}

std::vector<Decision> decide(const cv::Mat& outputs, const std::array<std::array<float, 3>, 2>& kind_margins,
                             const std::vector<bool>& specular) {
  std::vector<Decision> out(outputs.rows);
  for (int i = 0; i < outputs.rows; ++i) {
    Decision& d = out[i];
    const float* o = outputs.ptr<float>(i);
    d.type = argmax_type(o, &d.margin);
    for (int t = 0; t < 3; ++t) d.outputs[t] = o[t];
    const auto& margins = kind_margins[specular[static_cast<std::size_t>(i)] ? 1 : 0];
    d.accepted = d.type == 0 || d.margin >= margins[d.type];
  }
  return out;
}

}  // namespace doorsim::ensemble

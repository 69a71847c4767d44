#include "doorsim/ensemble/selection.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "doorsim/core/input_error.h"

namespace doorsim::ensemble {

std::vector<TypeSelection> select_classifiers(const std::vector<ConfigResult>& grid, const SelectionOptions& options) {
  std::set<int> types;
  for (const auto& c : grid) types.insert(c.type);
  if (types.empty()) throw InputError("grid", "", "", "no configurations to select from");
  std::vector<TypeSelection> out;
  std::map<int, std::vector<ConfigResult>> ranked;
  for (int t : types) {
    auto& all = ranked[t];
    for (const auto& c : grid)
      if (c.type == t && !c.fold_f05.empty()) all.push_back(c);
    if (all.size() < 2) throw InputError("grid", fmt::format("type {}", t), "", "fewer than 2 configurations with folds");
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.mean_f05 > b.mean_f05; });
    TypeSelection s;
    s.type = t;
    s.top.assign(all.begin(), all.begin() + std::min<std::size_t>(all.size(), options.top_n));
    std::vector<std::vector<double>> groups;
    for (const auto& c : s.top) groups.push_back(c.fold_f05);
    // The folds are shared (one assignment for the whole grid): a blocked design.
    for (const auto& g : groups) {
      if (g.size() != groups[0].size()) {
        throw InputError("grid", fmt::format("type {}", t), "",
                         "configurations with different numbers of folds: not one fold assignment, cannot pair them");
      }
    }
    s.tukey = tukey_hsd_blocked(groups, options.alpha);
    s.not_worse = not_significantly_worse(s.tukey);
    out.push_back(std::move(s));
  }
  // One per type from those not significantly worse than the best: the smallest footprint, each distinct (feature, PCA)
  // reduction counted once; ties go to the higher summed F0.5. Exhaustive (at most top_n^types).
  std::vector<int> pick(out.size(), 0), best_pick;
  double best_bytes = std::numeric_limits<double>::infinity(), best_f05 = -1;
  std::function<void(std::size_t)> search = [&](std::size_t i) {
    if (i == out.size()) {
      std::map<std::pair<FeatureKind, int>, std::size_t> reductions;
      double bytes = 0, f05 = 0;
      for (std::size_t t = 0; t < out.size(); ++t) {
        const ConfigResult& c = out[t].top[pick[t]];
        bytes += static_cast<double>(c.model_bytes);
        reductions[{c.feature, static_cast<int>(c.retained_variance * 100 + 0.5)}] = c.reduction_bytes;
        f05 += c.mean_f05;
      }
      for (const auto& [key, b] : reductions) bytes += static_cast<double>(b);
      if (bytes < best_bytes || (bytes == best_bytes && f05 > best_f05)) {
        best_bytes = bytes, best_f05 = f05, best_pick = pick;
      }
      return;
    }
    for (int e : out[i].not_worse) {
      pick[i] = e;
      search(i + 1);
    }
  };
  search(0);
  for (std::size_t t = 0; t < out.size(); ++t) {
    TypeSelection& s = out[t];
    s.chosen = best_pick[t];
    const ConfigResult& chosen = s.top[s.chosen];
    const auto& pool_all = ranked[s.type];
    std::vector<const ConfigResult*> pool;
    for (std::size_t i = 0; i < pool_all.size() && static_cast<int>(pool.size()) < options.complement_pool; ++i) {
      if (pool_all[i].id() != chosen.id()) pool.push_back(&pool_all[i]);
    }
    std::set<std::string> uncovered(chosen.misclassified.begin(), chosen.misclassified.end());
    std::vector<ConfigResult> set = {chosen};
    std::set<std::string> used = {chosen.id()};
    s.sets.push_back(set);
    s.uncovered.push_back(static_cast<int>(uncovered.size()));
    for (int r = 2; r <= options.max_set; ++r) {
      const ConfigResult* next = nullptr;
      int next_gain = -1;
      for (const ConfigResult* c : pool) {
        if (used.count(c->id())) continue;
        const std::set<std::string> wrong(c->misclassified.begin(), c->misclassified.end());
        int gain = 0;
        for (const auto& img : uncovered) gain += !wrong.count(img);
        if (gain > next_gain) next = c, next_gain = gain;  // pool is by decreasing F0.5: ties keep the better one
      }
      if (!next) break;
      used.insert(next->id());
      set.push_back(*next);
      const std::set<std::string> wrong(next->misclassified.begin(), next->misclassified.end());
      for (auto it = uncovered.begin(); it != uncovered.end();) it = wrong.count(*it) ? std::next(it) : uncovered.erase(it);
      s.sets.push_back(set);
      s.uncovered.push_back(static_cast<int>(uncovered.size()));
    }
  }
  return out;
}

std::string selection_markdown(const std::vector<TypeSelection>& selection) {
  std::ostringstream md;
  for (const auto& s : selection) {
    md << fmt::format("## Type {}: the {} best configurations and Tukey's HSD\n\n", s.type, s.top.size());
    const int best = best_group(s.tukey);
    const int conf = static_cast<int>(std::lround(100 * (1 - s.tukey.alpha)));
    md << fmt::format("| # | configuration | F0.5 mean ± std | difference to the best, Tukey {}% simultaneous interval | "
                      "not significantly worse than the best | memory (classifier + reduction) |\n|---|---|---|---|---|---|\n",
                      conf);
    for (std::size_t i = 0; i < s.top.size(); ++i) {
      const ConfigResult& c = s.top[i];
      const int ii = static_cast<int>(i);
      const bool nw = std::find(s.not_worse.begin(), s.not_worse.end(), ii) != s.not_worse.end();
      md << fmt::format("| {} | {}{} | {:.3f} ± {:.3f} | {} | {} | {:.1f} + {:.1f} kB |\n", i + 1, c.id(),
                        ii == s.chosen ? " **(chosen)**" : "", c.mean_f05, c.std_f05,
                        ii == best ? std::string("(the best)")
                                   : fmt::format("{:+.3f} [{:+.3f}, {:+.3f}]", s.tukey.means[ii] - s.tukey.means[best],
                                                 s.tukey.lower(ii, best), s.tukey.upper(ii, best)),
                        nw ? "yes" : "no", c.model_bytes / 1024.0, c.reduction_bytes / 1024.0);
    }
    md << fmt::format("\nTukey's HSD p-values, folds as blocks (every configuration saw the same folds: residual mean "
                      "square after the fold effect {:.3g}, df (g − 1)(k − 1) = {:.0f}, q({:.2f}) = {:.3f}; p < {:.2f}: "
                      "significantly different; \"not significantly worse\" is not \"equivalent\": the interval says how "
                      "much worse it may be), like thesis tables B.1–B.3:\n\n|  |",
                      s.tukey.mse, s.tukey.df, 1 - s.tukey.alpha, s.tukey.q_critical, s.tukey.alpha);
    for (std::size_t j = 0; j < s.top.size(); ++j) md << " " << j + 1 << " |";
    md << "\n|---|";
    for (std::size_t j = 0; j < s.top.size(); ++j) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < s.top.size(); ++i) {
      md << "| " << i + 1 << " |";
      for (std::size_t j = 0; j < s.top.size(); ++j) md << fmt::format(" {:.3f} |", s.tukey.p[i][j]);
      md << "\n";
    }
    md << fmt::format("\nComplementary sets (of the chosen one's {} misclassified images, how many the set still gets "
                      "wrong):\n\n",
                      s.sets.empty() ? 0 : s.sets[0][0].misclassified.size());
    for (std::size_t r = 0; r < s.sets.size(); ++r) {
      md << fmt::format("- C-{}: ", r + 1);
      for (std::size_t i = 0; i < s.sets[r].size(); ++i) md << (i ? ", " : "") << s.sets[r][i].id();
      md << fmt::format(" — {} still wrong\n", s.uncovered[r]);
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace doorsim::ensemble

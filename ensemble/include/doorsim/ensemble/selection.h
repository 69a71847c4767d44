#pragma once
// Choosing binary classifiers from a finished grid (thesis 7.4, 8.3): per type, Tukey's HSD on the
// per-fold F0.5 of the top configurations, blocked by fold (every configuration saw the same
// folds: tukey_hsd_blocked), keeps those not significantly worse than the best;
// among them one per type is chosen for the smallest memory footprint, a PCA shared between types
// counted once (8.3.4); then the complementary sets C-1 … C-r add, one at a time, the
// configuration that classifies correctly the most of the images the set still gets wrong.
#include <string>
#include <vector>

#include "doorsim/ensemble/training_run.h"
#include "doorsim/ensemble/tukey_hsd.h"

namespace doorsim::ensemble {

struct SelectionOptions {
  int top_n = 10;          ///< configurations compared by Tukey's test, per type
  int max_set = 4;         ///< C-1 … C-max_set
  int complement_pool = 20;  ///< complements come from this many best configurations of the type
  double alpha = 0.05;
};

struct TypeSelection {
  int type = 0;
  std::vector<ConfigResult> top;  ///< by decreasing mean F0.5
  TukeyResult tukey;              ///< on top's per-fold F0.5, blocked by fold
  std::vector<int> not_worse;     ///< indices into top not significantly worse than the best
  int chosen = 0;                 ///< index into top
  /// sets[r − 1] is C-r: the chosen configuration and its r − 1 complements.
  std::vector<std::vector<ConfigResult>> sets;
  /// Of the chosen configuration's misclassified images, how many each set still gets wrong
  /// (an image counts as covered when some member of the set classifies it correctly).
  std::vector<int> uncovered;
};

/// Types present in the grid, in order; throws InputError when a type has no configuration.
std::vector<TypeSelection> select_classifiers(const std::vector<ConfigResult>& grid, const SelectionOptions& options = {});

/// Markdown: per type the top configurations with the simultaneous 95% interval of each one's
/// difference to the best, Tukey's p-values like thesis tables B.1–B.3, those not significantly
/// worse, the choice and the sets C-1 … C-r.
std::string selection_markdown(const std::vector<TypeSelection>& selection);

}  // namespace doorsim::ensemble

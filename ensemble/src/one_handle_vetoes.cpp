// The run's one-handle-per-door check on a labelled split's outputs: what the margins leave out
// with one_handle_margins, and what the test split's operating point applies.
#include <limits>
#include <map>

#include "doorsim/ensemble/stacked_ensemble.h"

namespace doorsim::ensemble {

std::vector<std::array<bool, 3>> with_one_handle_vetoes(const cv::Mat& outputs, const LabelledSet& set) {
  std::vector<std::array<bool, 3>> vetoed = set.vetoed;
  const std::size_t n = static_cast<std::size_t>(outputs.rows);
  if (set.doors.size() != n || set.edge_m.size() != n) return vetoed;
  if (vetoed.empty()) vetoed.assign(n, {false, false, false});
  // The competitors: Type 1/2 answers no other check vetoes. Per door, the one nearest its edge.
  std::vector<char> competes(n, 0);
  std::vector<float> margin(n, 0.0f);
  std::map<int, std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    const int type = argmax_type(outputs.ptr<float>(static_cast<int>(i)), &margin[i]);
    competes[i] = type != 0 && set.doors[i] >= 0 && !vetoed[i][type];
    if (!competes[i]) continue;
    const auto it = kept.find(set.doors[i]);
    if (it == kept.end()) {
      kept.emplace(set.doors[i], i);
      continue;
    }
    const std::size_t j = it->second;
    if (set.edge_m[i] < set.edge_m[j] || (set.edge_m[i] == set.edge_m[j] && margin[i] > margin[j])) it->second = i;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (competes[i] && kept.at(set.doors[i]) != i) vetoed[i][1] = vetoed[i][2] = true;
  }
  return vetoed;
}

}  // namespace doorsim::ensemble

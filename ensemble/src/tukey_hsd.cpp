#include "doorsim/ensemble/tukey_hsd.h"

#include <cmath>
#include <stdexcept>

#include "doorsim/ensemble/studentized_range.h"

namespace doorsim::ensemble {

TukeyResult tukey_hsd(const std::vector<std::vector<double>>& groups) {
  const int k = static_cast<int>(groups.size());
  TukeyResult r;
  r.p.assign(k, std::vector<double>(k, 1.0));
  std::size_t total = 0;
  double ss_within = 0.0;
  for (const auto& g : groups) {
    if (g.empty()) throw std::invalid_argument("Tukey HSD: an empty group");
    double mean = 0.0;
    for (double v : g) mean += v;
    mean /= static_cast<double>(g.size());
    for (double v : g) ss_within += (v - mean) * (v - mean);
    r.means.push_back(mean);
    total += g.size();
  }
  if (k < 2) return r;
  if (total <= static_cast<std::size_t>(k)) throw std::invalid_argument("Tukey HSD: no degrees of freedom");
  r.df = static_cast<double>(total - k);
  r.mse = ss_within / r.df;
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      const double diff = std::abs(r.means[i] - r.means[j]);
      const double se = std::sqrt(0.5 * r.mse * (1.0 / groups[i].size() + 1.0 / groups[j].size()));
      double p;
      if (se > 0.0) {
        p = 1.0 - studentized_range_cdf(diff / se, k, r.df);
      } else {
        p = diff > 0.0 ? 0.0 : 1.0;  // no variance at all: any difference is certain
      }
      r.p[i][j] = r.p[j][i] = std::max(0.0, std::min(1.0, p));
    }
  }
  return r;
}

std::vector<int> equivalent_to_best(const TukeyResult& result, double alpha) {
  const int k = static_cast<int>(result.means.size());
  if (k == 0) return {};
  int best = 0;
  for (int i = 1; i < k; ++i)
    if (result.means[i] > result.means[best]) best = i;
  std::vector<int> out;
  for (int i = 0; i < k; ++i)
    if (i == best || result.p[best][i] >= alpha) out.push_back(i);
  return out;
}

}  // namespace doorsim::ensemble

#include "doorsim/ensemble/tukey_hsd.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "doorsim/ensemble/studentized_range.h"

namespace doorsim::ensemble {

namespace {
// The critical value, computed once per (g, df, alpha): a root search over the distribution
// costs tens of its evaluations, and the protocol asks for the same few again and again.
double critical_q(int g, double df, double alpha) {
  static std::mutex m;
  static std::map<std::tuple<int, double, double>, double> cache;
  const auto key = std::make_tuple(g, df, alpha);
  {
    std::lock_guard<std::mutex> lock(m);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  const double q = studentized_range_quantile(1.0 - alpha, g, df);
  std::lock_guard<std::mutex> lock(m);
  return cache.emplace(key, q).first->second;
}

// p-values from the means, standard errors and the studentized range for g means and df.
void fill_p(TukeyResult& r) {
  const int g = static_cast<int>(r.means.size());
  r.q_critical = r.df > 0 ? critical_q(g, r.df, r.alpha) : 0.0;
  for (int i = 0; i < g; ++i) {
    for (int j = i + 1; j < g; ++j) {
      const double diff = std::abs(r.means[i] - r.means[j]);
      const double se = r.se[i][j];
      double p;
      if (se > 0.0) {
        p = 1.0 - studentized_range_cdf(diff / se, g, r.df);
      } else {
        p = diff > 0.0 ? 0.0 : 1.0;  // no residual variance at all: any difference is certain
      }
      r.p[i][j] = r.p[j][i] = std::max(0.0, std::min(1.0, p));
    }
  }
}
}  // namespace

double TukeyResult::lower(int i, int j) const { return means[i] - means[j] - q_critical * se[i][j]; }
double TukeyResult::upper(int i, int j) const { return means[i] - means[j] + q_critical * se[i][j]; }

TukeyResult tukey_hsd(const std::vector<std::vector<double>>& groups, double alpha) {
  const int g = static_cast<int>(groups.size());
  TukeyResult r;
  r.alpha = alpha;
  r.p.assign(g, std::vector<double>(g, 1.0));
  r.se.assign(g, std::vector<double>(g, 0.0));
  std::size_t total = 0;
  double ss_within = 0.0;
  for (const auto& v : groups) {
    if (v.empty()) throw std::invalid_argument("Tukey HSD: an empty group");
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) ss_within += (x - mean) * (x - mean);
    r.means.push_back(mean);
    total += v.size();
  }
  if (g < 2) return r;
  if (total <= static_cast<std::size_t>(g)) throw std::invalid_argument("Tukey HSD: no degrees of freedom");
  r.df = static_cast<double>(total - g);
  r.mse = ss_within / r.df;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j)
      if (i != j) r.se[i][j] = std::sqrt(0.5 * r.mse * (1.0 / groups[i].size() + 1.0 / groups[j].size()));
  fill_p(r);
  return r;
}

TukeyResult tukey_hsd_blocked(const std::vector<std::vector<double>>& rows, double alpha) {
  const int g = static_cast<int>(rows.size());
  if (g < 2) throw std::invalid_argument("Tukey HSD (blocked): fewer than 2 configurations");
  const int k = static_cast<int>(rows[0].size());
  if (k < 2) throw std::invalid_argument("Tukey HSD (blocked): fewer than 2 folds");
  for (const auto& v : rows)
    if (static_cast<int>(v.size()) != k) throw std::invalid_argument("Tukey HSD (blocked): configurations with different folds");
  TukeyResult r;
  r.blocked = true;
  r.alpha = alpha;
  r.p.assign(g, std::vector<double>(g, 1.0));
  r.se.assign(g, std::vector<double>(g, 0.0));
  std::vector<double> block(k, 0.0);
  double grand = 0.0;
  for (const auto& v : rows) {
    double mean = 0.0;
    for (int j = 0; j < k; ++j) mean += v[j], block[j] += v[j] / g;
    r.means.push_back(mean / k);
    grand += mean / k / g;
  }
  double ss_error = 0.0;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < k; ++j) {
      const double e = rows[i][j] - r.means[i] - block[j] + grand;
      ss_error += e * e;
    }
  r.df = static_cast<double>((g - 1) * (k - 1));
  r.mse = ss_error / r.df;
  const double se = std::sqrt(r.mse / k);
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j)
      if (i != j) r.se[i][j] = se;
  fill_p(r);
  return r;
}

int best_group(const TukeyResult& result) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(result.means.size()); ++i)
    if (result.means[i] > result.means[best]) best = i;
  return best;
}

std::vector<int> not_significantly_worse(const TukeyResult& result) {
  const int g = static_cast<int>(result.means.size());
  if (g == 0) return {};
  const int best = best_group(result);
  std::vector<int> out;
  for (int i = 0; i < g; ++i)
    if (i == best || result.p[best][i] >= result.alpha) out.push_back(i);
  return out;
}

}  // namespace doorsim::ensemble

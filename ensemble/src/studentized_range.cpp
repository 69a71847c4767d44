#include "doorsim/ensemble/studentized_range.h"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace doorsim::ensemble {
namespace {

// 16-point Gauss–Legendre nodes and weights on [−1, 1] (positive half; symmetric).
constexpr std::array<double, 8> kNode = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                         0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                         0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kWeight = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                           0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                           0.0622535239386479, 0.0271524594117541};

template <class F>
double gauss_legendre(F&& f, double a, double b, int pieces) {
  const double h = (b - a) / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double mid = a + (p + 0.5) * h, half = 0.5 * h;
    for (std::size_t i = 0; i < kNode.size(); ++i) {
      sum += kWeight[i] * (f(mid - half * kNode[i]) + f(mid + half * kNode[i]));
    }
  }
  return sum * 0.5 * h;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }

// P(range of k standard normals < w).
double range_cdf(double w, int k) {
  if (w <= 0.0) return 0.0;
  const auto integrand = [&](double z) {
    const double inside = normal_cdf(z) - normal_cdf(z - w);
    return inside > 0.0 ? normal_pdf(z) * std::pow(inside, k - 1) : 0.0;
  };
  // The integrand lives where z is within the normal's bulk and z − w is not far below it.
  return std::min(1.0, k * gauss_legendre(integrand, -8.5, 8.5, 24));
}

// Density of s = sqrt(χ²_df / df), in log form.
double log_s_density(double s, double df) {
  const double h = 0.5 * df;
  return std::log(2.0) + h * std::log(h) - std::lgamma(h) + (df - 1.0) * std::log(s) - h * s * s;
}

}  // namespace

double studentized_range_cdf(double q, int k, double df) {
  if (k < 2) throw std::invalid_argument("studentized range: k must be at least 2");
  if (!(df >= 1.0)) throw std::invalid_argument("studentized range: df must be at least 1");
  if (!(q > 0.0)) return 0.0;
  if (std::isinf(q)) return 1.0;
  if (df > 1e5) return range_cdf(q, k);
  // s concentrates around 1 with spread about 1/sqrt(2 df); integrate over u = log s, where the
  // density is smooth and nearly Gaussian even for small df.
  const double spread = 1.0 / std::sqrt(2.0 * df);
  const double width = std::max(spread, 0.05);
  const double lo = -14.0 * width - (df < 10 ? 4.0 : 0.0), hi = 12.0 * width + (df < 10 ? 1.0 : 0.0);
  const auto integrand = [&](double u) {
    const double s = std::exp(u);
    const double log_f = log_s_density(s, df) + u;  // ds = s du
    return log_f < -700.0 ? 0.0 : std::exp(log_f) * range_cdf(q * s, k);
  };
  return std::min(1.0, std::max(0.0, gauss_legendre(integrand, lo, hi, 20)));
}

double studentized_range_quantile(double p, int k, double df) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("studentized range: p must be in (0, 1)");
  double lo = 0.0, hi = 1.0;
  while (studentized_range_cdf(hi, k, df) < p) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6) return std::numeric_limits<double>::infinity();
  }
  // Illinois (regula falsi with halving) on the bracket: the CDF is monotone and smooth.
  double flo = studentized_range_cdf(lo, k, df) - p, fhi = studentized_range_cdf(hi, k, df) - p;
  int side = 0;
  for (int i = 0; i < 100 && hi - lo > 1e-10 * hi; ++i) {
    const double x = (lo * fhi - hi * flo) / (fhi - flo);
    const double fx = studentized_range_cdf(x, k, df) - p;
    if (fx == 0.0) return x;
    if ((fx < 0) == (flo < 0)) {
      lo = x, flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = x, fhi = fx;
      if (side == 1) flo *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace doorsim::ensemble

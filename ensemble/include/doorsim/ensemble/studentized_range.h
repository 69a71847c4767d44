#pragma once
// The studentized range distribution (the range of k independent standard normal means divided by
// an independent estimate of their standard deviation with df degrees of freedom), for Tukey's
// honestly-significant-difference test (thesis 8.3, appendix B).
//
// P(Q < q) = ∫₀^∞ f(s) · W(q·s) ds, where s = sqrt(χ²_df / df) and W(w) = k ∫ φ(z) [Φ(z) − Φ(z−w)]^(k−1) dz
// is the distribution of the range of k standard normals; both integrals by Gauss–Legendre
// quadrature on subintervals. Accurate to about 1e-7 for 2 ≤ k ≤ 100, df ≥ 2.
namespace doorsim::ensemble {

/// The probability that the range of k normal values, studentized with df degrees of freedom, is
/// below q (q ≥ 0). df = infinity (or above 1e5) gives the unstudentized range.
double studentized_range_cdf(double q, int k, double df);
/// The q with studentized_range_cdf(q, k, df) = p, for 0 < p < 1.
double studentized_range_quantile(double p, int k, double df);

}  // namespace doorsim::ensemble

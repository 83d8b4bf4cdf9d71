#pragma once
// Quantiles for consistency tests (NEES/NIS bands).
namespace imanav::filters {

// Inverse standard-normal CDF: Acklam's rational approximation (relative
// error 1.2e-9) refined by one Halley step on erfc (close to double precision).
double normalQuantile(double p);

// Regularised lower incomplete gamma P(a, x) (series / Lentz continued fraction).
double regularizedGammaP(double a, double x);

// Chi-square CDF with k degrees of freedom: P(k/2, x/2).
double chiSquareCdf(double x, double k);

// Chi-square quantile: Wilson-Hilferty start
//   x = k (1 - 2/(9k) + z_p sqrt(2/(9k)))^3,
// refined by Newton iterations on chiSquareCdf to a relative 1e-12 (so it is
// also exact for small k where Wilson-Hilferty alone is off by ~1e-2).
double chiSquareQuantile(double p, double k);

}  // namespace imanav::filters

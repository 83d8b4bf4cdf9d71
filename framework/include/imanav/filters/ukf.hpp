#pragma once
// Unscented Kalman filter, the local/global filter of the paper (eqs. 8-20),
// with the standard (Wan & van der Merwe) mean weight W0(m) = lambda/(n+lambda).
#include <optional>

#include "imanav/filters/sigma_point_filter.hpp"

namespace imanav::filters {

// Weights of the eq.-(16) innovation covariance.
enum class InnovationWeights {
  Covariance,  // W(c): the standard UKF, consistent with eqs. (12) and (17)
  Mean,        // W(m): eq. (16) as printed in the paper
};

struct UkfParams {
  // Sigma-point spread, gamma = sqrt(n + lambda), lambda = alpha^2 (n + kappa) - n.
  double alpha = 1.0;
  // Prior-distribution term of W0(c); 2 is optimal for a Gaussian prior.
  double beta = 2.0;
  // Unset: kappa = 3 - n (the paper), so n + lambda = 3 alpha^2 for every n.
  std::optional<double> kappa;
  InnovationWeights innovation_weights = InnovationWeights::Covariance;
  // With W0(c) < 0 a covariance may come out indefinite; if so recompute it
  // with W0(c) = 0 (positive semi-definite by construction) instead of failing.
  bool psd_fallback = true;
  // Eqs. (14)-(17) in closed form for a measurement model z = d .* x (the
  // local filters' eq. 7), equal to the sigma-point sums to rounding; false
  // always sums the points.
  bool closed_form_linear_update = true;
  CheckParams checks;

  // "" if valid, otherwise the reason.
  const char* validate() const;
};

class Ukf : public SigmaPointFilter {
 public:
  // Throws std::invalid_argument if params.validate() fails.
  explicit Ukf(const UkfParams& params = {});

  std::string_view name() const override { return "ukf"; }
  const UkfParams& params() const { return params_; }

  // Sigma-point spread and weights for dimension n (paper, below eq. 12).
  // Returns false if n + kappa <= 0.
  static bool layoutFor(const UkfParams& params, int n, SigmaLayout& out);

 protected:
  FilterStatus configure(int n) override;

 private:
  UkfParams params_;
};

}  // namespace imanav::filters

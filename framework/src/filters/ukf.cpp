#include "imanav/filters/ukf.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace imanav::filters {

const char* UkfParams::validate() const {
  if (!(std::isfinite(alpha) && alpha > 0.0)) return "alpha must be finite and > 0";
  if (!std::isfinite(beta)) return "beta must be finite";
  if (kappa && !std::isfinite(*kappa)) return "kappa must be finite";
  return checks.validate();
}

Ukf::Ukf(const UkfParams& params) : SigmaPointFilter(params.checks), params_(params) {
  const char* why = params_.validate();
  if (*why) throw std::invalid_argument(std::string("UkfParams: ") + why);
}

bool Ukf::layoutFor(const UkfParams& p, int n, SigmaLayout& out) {
  const double kappa = p.kappa ? *p.kappa : 3.0 - n;
  const double a2 = p.alpha * p.alpha;
  const double lambda = a2 * (n + kappa) - n;
  const double spread = n + lambda;  // = alpha^2 (n + kappa)
  if (!(spread > 0.0)) return false;
  out.gamma = std::sqrt(spread);
  out.center = true;
  out.wm.setConstant(2 * n + 1, 0.5 / spread);  // W_j(m) = W_j(c) = 1/(2(n+lambda))
  out.wc = out.wm;
  out.wm(0) = lambda / spread;  // standard W0(m); the paper misprints 1/(n+lambda)
  out.wc(0) = lambda / spread + 1.0 - a2 + p.beta;
  out.innovation_mean_weights = p.innovation_weights == InnovationWeights::Mean;
  out.psd_fallback = p.psd_fallback;
  out.closed_form_linear = p.closed_form_linear_update;
  return true;
}

FilterStatus Ukf::configure(int n) {
  SigmaLayout layout;
  if (!layoutFor(params_, n, layout))
    return FilterStatus::error(StatusCode::NumericalFailure,
                               "ukf: n + kappa must be > 0 (n = %d)", n);
  layout_ = layout;
  return FilterStatus::success();
}

}  // namespace imanav::filters

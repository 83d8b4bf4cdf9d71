#include "imanav/filters/ckf.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace imanav::filters {

Ckf::Ckf(const CkfParams& params) : SigmaPointFilter(params.checks), params_(params) {
  const char* why = params_.validate();
  if (*why) throw std::invalid_argument(std::string("CkfParams: ") + why);
}

FilterStatus Ckf::configure(int n) {
  SigmaLayout layout;
  layout.gamma = std::sqrt(static_cast<double>(n));
  layout.center = false;
  layout.wm.setConstant(2 * n, 0.5 / n);
  layout.wc = layout.wm;
  layout.innovation_mean_weights = false;
  layout.psd_fallback = false;  // all weights positive: PSD by construction
  layout.closed_form_linear = params_.closed_form_linear_update;
  layout_ = layout;
  return FilterStatus::success();
}

}  // namespace imanav::filters

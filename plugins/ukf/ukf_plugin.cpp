// Filter plugin `ukf`: the paper's unscented Kalman filter, eqs. (8)-(20).
#include "imanav/filters/ukf.hpp"
#include "imanav/runtime/filter_plugin.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ukf";
  d.kind = imanav::PluginKind::Filter;
  d.version = "1.0.0";
  d.summary = "Unscented Kalman filter exactly as the paper's eqs. (8)-(20), scaled sigma points, lower Cholesky";
  const imanav::filters::UkfParams defaults;
  d.params.real("alpha").def(defaults.alpha).in(1e-4, 10).help("sigma-point spread: lambda = alpha^2 (n + kappa) - n");
  d.params.real("beta").def(defaults.beta).in(0, 10).help("prior term of W0(c); 2 is optimal for a Gaussian prior");
  d.params.real("kappa").help("secondary spread; unset means the paper's kappa = 3 - n");
  d.params.text("innovation_weights").def("covariance").oneOf({"covariance", "mean"})
      .help("weights of the innovation covariance, eq. (16): covariance = W(c) (standard), mean = W(m) (as printed)");
  d.params.flag("psd_fallback").def(defaults.psd_fallback)
      .help("recompute a covariance with W0(c) = 0 if a negative W0(c) makes it indefinite");
  d.params.flag("closed_form_linear_update").def(defaults.closed_form_linear_update)
      .help("eqs. (14)-(17) in closed form for a measurement z = d .* x (the local filters' eq. 7), equal to the sigma-point sums to rounding; false always sums the points");
  imanav::addFilterCheckParams(d.params);
  d.create_filter = [](const imanav::ParamSet& p) -> std::unique_ptr<imanav::filters::Filter> {
    imanav::filters::UkfParams u;
    u.alpha = p.real("alpha");
    u.beta = p.real("beta");
    if (p.has("kappa")) u.kappa = p.real("kappa");
    u.innovation_weights = p.text("innovation_weights") == "mean" ? imanav::filters::InnovationWeights::Mean
                                                                  : imanav::filters::InnovationWeights::Covariance;
    u.psd_fallback = p.flag("psd_fallback");
    u.closed_form_linear_update = p.flag("closed_form_linear_update");
    u.checks = imanav::readFilterCheckParams(p);
    return std::make_unique<imanav::filters::Ukf>(u);
  };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

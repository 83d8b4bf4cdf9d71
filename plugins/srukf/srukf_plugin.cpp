// Filter plugin `srukf`: square-root UKF, covariance kept as a Cholesky
// factor so it stays positive semi-definite over long runs.
#include "imanav/filters/srukf.hpp"
#include "imanav/runtime/filter_plugin.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "srukf";
  d.kind = imanav::PluginKind::Filter;
  d.version = "1.0.0";
  d.summary = "Square-root unscented Kalman filter (van der Merwe & Wan 2001), same sigma points as ukf";
  const imanav::filters::SrUkfParams defaults;
  d.params.real("alpha").def(defaults.alpha).in(1e-4, 10).help("sigma-point spread: lambda = alpha^2 (n + kappa) - n");
  d.params.real("beta").def(defaults.beta).in(0, 10).help("prior term of W0(c); 2 is optimal for a Gaussian prior");
  d.params.real("kappa").help("secondary spread; unset means kappa = 3 - n");
  d.params.flag("psd_fallback").def(defaults.psd_fallback)
      .help("drop the W0(c) < 0 term if its Cholesky downdate fails");
  imanav::addFilterCheckParams(d.params);
  d.create_filter = [](const imanav::ParamSet& p) -> std::unique_ptr<imanav::filters::Filter> {
    imanav::filters::SrUkfParams u;
    u.alpha = p.real("alpha");
    u.beta = p.real("beta");
    if (p.has("kappa")) u.kappa = p.real("kappa");
    u.psd_fallback = p.flag("psd_fallback");
    u.checks = imanav::readFilterCheckParams(p);
    return std::make_unique<imanav::filters::SrUkf>(u);
  };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

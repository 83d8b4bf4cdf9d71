// Filter plugin `ckf`: third-degree spherical-radial cubature Kalman filter.
#include "imanav/filters/ckf.hpp"
#include "imanav/runtime/filter_plugin.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ckf";
  d.kind = imanav::PluginKind::Filter;
  d.version = "1.0.0";
  d.summary = "Cubature Kalman filter: 2n points +/- sqrt(n) columns of the lower Cholesky factor, equal weights";
  const imanav::filters::CkfParams defaults;
  d.params.flag("closed_form_linear_update").def(defaults.closed_form_linear_update)
      .help("eqs. (14)-(17) in closed form for a measurement z = d .* x (the local filters' eq. 7), equal to the sigma-point sums to rounding; false always sums the points");
  imanav::addFilterCheckParams(d.params);
  d.create_filter = [](const imanav::ParamSet& p) -> std::unique_ptr<imanav::filters::Filter> {
    imanav::filters::CkfParams c;
    c.closed_form_linear_update = p.flag("closed_form_linear_update");
    c.checks = imanav::readFilterCheckParams(p);
    return std::make_unique<imanav::filters::Ckf>(c);
  };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

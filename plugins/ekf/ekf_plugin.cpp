// Filter plugin `ekf`: extended Kalman filter, analytic Jacobians where the
// model gives them, central differences otherwise, Joseph-form update.
#include "imanav/filters/ekf.hpp"
#include "imanav/runtime/filter_plugin.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ekf";
  d.kind = imanav::PluginKind::Filter;
  d.version = "1.0.0";
  d.summary = "Extended Kalman filter: analytic or central-difference Jacobians, Joseph-form covariance update";
  const imanav::filters::EkfParams defaults;
  d.params.real("numeric_step").def(defaults.numeric_step).in(1e-12, 1)
      .help("relative central-difference step when a model has no analytic Jacobian");
  imanav::addFilterCheckParams(d.params);
  d.create_filter = [](const imanav::ParamSet& p) -> std::unique_ptr<imanav::filters::Filter> {
    imanav::filters::EkfParams e;
    e.numeric_step = p.real("numeric_step");
    e.checks = imanav::readFilterCheckParams(p);
    return std::make_unique<imanav::filters::Ekf>(e);
  };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

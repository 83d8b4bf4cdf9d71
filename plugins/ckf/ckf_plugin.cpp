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
  imanav::addFilterCheckParams(d.params);
  d.create_filter = [](const imanav::ParamSet& p) -> std::unique_ptr<imanav::filters::Filter> {
    imanav::filters::CkfParams c;
    c.checks = imanav::readFilterCheckParams(p);
    return std::make_unique<imanav::filters::Ckf>(c);
  };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

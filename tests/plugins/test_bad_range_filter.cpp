// Non-conforming filter plugin: the default of `numeric_step` lies outside
// its own declared range (the EKF itself works).
#include "imanav/filters/ekf.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_range_filter";
  d.kind = imanav::PluginKind::Filter;
  d.version = "0.1";
  d.summary = "EKF whose default numeric_step is outside its range";
  d.params.real("numeric_step").def(1e-5).in(1e-3, 1).help("central-difference step");
  d.create_filter = [](const imanav::ParamSet& p) -> std::unique_ptr<imanav::filters::Filter> {
    imanav::filters::EkfParams e;
    e.numeric_step = p.real("numeric_step");
    return std::make_unique<imanav::filters::Ekf>(e);
  };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

// Non-conforming filter plugin: an EKF wrapper that reports success for a
// measurement containing NaN without looking at it.
#include <cmath>

#include "imanav/filters/ekf.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

using namespace imanav::filters;

class Unchecked final : public Filter {
 public:
  std::string_view name() const override { return "unchecked"; }
  FilterStatus reset(const StateVector& x0, const StateMatrix& P0) override { return ekf_.reset(x0, P0); }
  FilterStatus predict(const ProcessModel& m, const StateMatrix& Q, double dt) override {
    return ekf_.predict(m, Q, dt);
  }
  FilterStatus update(const MeasurementModel& m, const MeasVector& z, const MeasMatrix& R) override {
    if (!z.allFinite()) return FilterStatus::success();
    return ekf_.update(m, z, R);
  }
  const StateVector& state() const override { return ekf_.state(); }
  StateMatrix covariance() const override { return ekf_.covariance(); }
  const MeasVector& lastInnovation() const override { return ekf_.lastInnovation(); }
  const MeasMatrix& lastInnovationCovariance() const override { return ekf_.lastInnovationCovariance(); }
  FilterStatus setState(const StateVector& x) override { return ekf_.setState(x); }
  FilterStatus setState(const StateVector& x, const StateMatrix& P) override { return ekf_.setState(x, P); }

 private:
  Ekf ekf_;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "test_bad_unchecked_filter";
  d.kind = imanav::PluginKind::Filter;
  d.version = "0.1";
  d.summary = "EKF that accepts NaN measurements";
  d.create_filter = [](const imanav::ParamSet&) -> std::unique_ptr<Filter> { return std::make_unique<Unchecked>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)

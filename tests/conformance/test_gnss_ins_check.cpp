// The conformance kit's GNSS/INS check (gnss_ins_error_states): a correct
// filter passes with 9, 15 and 21 states; one that understates its process
// noise is caught by the NEES band. (An overstated Q is not: with Q x 1e4 the
// NEES per state is still 0.63, the 1 Hz fixes bound the covariance.)
#include <catch2/catch.hpp>

#include "conformance_fixtures.hpp"
#include "imanav/filters/ukf.hpp"

using namespace imanav;
using namespace imanav::conformance;
using namespace imanav::conformance::test;

namespace {

// The built-in UKF with its process noise scaled by `q_scale`.
class ScaledNoiseUkf final : public filters::Ukf {
 public:
  explicit ScaledNoiseUkf(double q_scale) : q_scale_(q_scale) {}
  filters::FilterStatus predict(const filters::ProcessModel& model, const filters::StateMatrix& Q, double dt) override {
    return filters::Ukf::predict(model, q_scale_ * Q, dt);
  }

 private:
  double q_scale_;
};

PluginDescriptor scaledUkf(double q_scale) {
  PluginDescriptor d;
  d.name = "scaled_ukf";
  d.kind = PluginKind::Filter;
  d.version = "1.0";
  d.summary = "UKF with scaled Q";
  d.create_filter = [q_scale](const ParamSet&) { return std::make_unique<ScaledNoiseUkf>(q_scale); };
  return d;
}

const CheckLine& gnssLine(const std::vector<CheckLine>& lines) {
  const CheckLine* l = findLine(lines, "gnss_ins_error_states");
  REQUIRE(l);
  return *l;
}

}  // namespace

TEST_CASE("gnss_ins_error_states: a consistent filter passes with 9, 15 and 21 states", "[conformance][gnss_ins]") {
  const auto lines = checkPlugin(scaledUkf(1.0), nullptr, quick());
  const CheckLine& l = gnssLine(lines);
  INFO(formatLine(l));
  CHECK(l.pass);
  CHECK_THAT(l.detail, Catch::Contains("9 states") && Catch::Contains("15 states") && Catch::Contains("21 states"));
  CHECK(l.measured > 0.5);
  CHECK(l.measured < 2.0);
}

TEST_CASE("gnss_ins_error_states: an understated process noise fails the NEES band", "[conformance][gnss_ins]") {
  for (double scale : {0.1, 0.01}) {
    const auto lines = checkPlugin(scaledUkf(scale), nullptr, quick());
    const CheckLine& l = gnssLine(lines);
    INFO("Q x " << scale << ": " << formatLine(l));
    CHECK_FALSE(l.pass);
    CHECK_THAT(l.detail, Catch::Contains("out of band"));
  }
}

// Every conformance check on every filter.
#include <catch2/catch.hpp>

#include "test_filter_list.hpp"

using namespace imanav::filters;

namespace {

// Monte-Carlo seeds, fixed before looking at any result. A consistent filter
// fails one 95% band with probability 5%; requiring 2 of 3 seeds brings the
// false-alarm rate of a check to 0.7%, while an inconsistent filter fails all.
constexpr std::uint64_t kSeeds[] = {101, 102, 103};

void report(const std::string& filter, const CheckResult& r) {
  INFO(filter << " / " << r.name << ": measured " << r.measured << ", threshold " << r.threshold
              << " (" << r.detail << ")");
  CHECK(r.pass);
}

}  // namespace

TEST_CASE("linear-Gaussian model: every filter equals the Kalman filter", "[conformance]") {
  for (const auto& f : filters_test::allFilters()) report(f.name, checkLinearGaussian(f.make));
}

TEST_CASE("covariance stays SPD over 1e5 steps of a weakly observable model",
          "[conformance][slow]") {
  for (const auto& f : filters_test::allFilters())
    report(f.name, checkCovarianceStability(f.make));
}

TEST_CASE("bad inputs give the right status and change nothing", "[conformance]") {
  for (const auto& f : filters_test::allFilters()) report(f.name, checkBadInputs(f.make));
}

TEST_CASE("filters are deterministic", "[conformance]") {
  for (const auto& f : filters_test::allFilters()) report(f.name, checkDeterminism(f.make));
}

TEST_CASE("Monte-Carlo NEES and NIS inside the 95% band on range-bearing tracking",
          "[conformance][slow]") {
  for (const auto& f : filters_test::allFilters()) {
    int nees_pass = 0, nis_pass = 0;
    std::string detail;
    for (std::uint64_t seed : kSeeds) {
      ConsistencyOptions o;
      o.seed = seed;
      const auto r = checkConsistency(f.make, o);
      nees_pass += r[0].pass;
      nis_pass += r[1].pass;
      detail += "seed " + std::to_string(seed) + ": NEES " + std::to_string(r[0].measured) +
                ", NIS " + std::to_string(r[1].measured) + "; " + r[0].detail + "\n";
    }
    INFO(f.name << "\n" << detail);
    CHECK(nees_pass >= 2);
    CHECK(nis_pass >= 2);
  }
}

TEST_CASE("runConformance with default options passes for every filter", "[conformance][slow]") {
  for (const auto& f : filters_test::allFilters()) {
    const auto results = runConformance(f.make);
    CHECK(results.size() == 6);
    for (const auto& r : results) report(f.name, r);
  }
}

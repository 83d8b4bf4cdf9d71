#include "filter_checks.hpp"

#include <cstdio>

#include "gnss_ins_check.hpp"
#include "imanav/filters/chi_square.hpp"

namespace imanav::conformance::detail {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string band(const filters::ConsistencyOptions& c, int dim) {
  const double samples = static_cast<double>(c.runs) * c.steps;
  const double lo = filters::chiSquareQuantile(0.5 * (1.0 - c.confidence), samples * dim) / samples;
  const double hi = filters::chiSquareQuantile(0.5 * (1.0 + c.confidence), samples * dim) / samples;
  return "in [" + num(lo) + ", " + num(hi) + "]";
}

CheckLine toLine(const PluginDescriptor& d, const filters::CheckResult& r, const filters::ConformanceOptions& fo) {
  CheckLine l;
  l.plugin = d.name;
  l.check = r.name;
  l.pass = r.pass;
  l.measured = r.measured;
  l.threshold = r.threshold;
  l.detail = r.detail;
  if (r.name == "linear_gaussian_equals_kf") {
    l.measure = "max|dx|";
    l.bound = "<= " + num(r.threshold);
  } else if (r.name == "covariance_stays_spd") {
    l.measure = "failed_steps";
    l.bound = "= 0 of " + std::to_string(fo.stability.steps);
  } else if (r.name == "monte_carlo_nees") {
    l.measure = "NEES";
    l.bound = band(fo.consistency, 4);
  } else if (r.name == "monte_carlo_nis") {
    l.measure = "NIS";
    l.bound = band(fo.consistency, 2);
  } else if (r.name == "bad_inputs_rejected") {
    l.measure = "failed_cases";
    l.bound = "= 0";
  } else {
    l.measure = "differing_steps";
    l.bound = "= 0";
  }
  return l;
}

}  // namespace

filters::ConformanceOptions filterOptions(const ConformanceOptions& o) {
  filters::ConformanceOptions fo;
  if (o.quick) {
    fo.stability.steps = 10000;
    fo.consistency.runs = 20;
    fo.consistency.steps = 50;
  }
  if (o.seed) {
    fo.linear.seed = *o.seed;
    fo.stability.seed = *o.seed + 1;
    fo.consistency.seed = *o.seed + 2;
    fo.determinism_seed = *o.seed + 3;
  }
  return fo;
}

std::vector<CheckLine> filterChecks(const PluginDescriptor& d, const ParamSet& params, const ConformanceOptions& o) {
  CheckLine builds;
  builds.plugin = d.name;
  builds.check = "filter_builds";
  try {
    const auto f = d.create_filter(params);
    builds.pass = f && !f->name().empty();
    builds.detail = !f ? "create_filter returned null"
                       : f->name().empty() ? "the filter's name() is empty"
                                           : "name() = '" + std::string(f->name()) + "'";
  } catch (const std::exception& e) {
    builds.detail = std::string("create_filter threw: ") + e.what();
  }
  if (!builds.pass) return {builds};
  std::vector<CheckLine> out{builds};
  const filters::FilterFactory make = [&d, &params] { return d.create_filter(params); };
  const filters::ConformanceOptions fo = filterOptions(o);
  for (const auto& r : filters::runConformance(make, fo)) out.push_back(toLine(d, r, fo));
  out.push_back(gnssInsCheck(d, make, o));
  return out;
}

}  // namespace imanav::conformance::detail

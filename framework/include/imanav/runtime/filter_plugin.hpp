#pragma once
// Helpers shared by the filter plugins: the input-check parameters every
// estimator takes, declared once.
#include "imanav/filters/detail/input_checks.hpp"
#include "imanav/runtime/params.hpp"

namespace imanav {

inline void addFilterCheckParams(ParamSchema& s) {
  const filters::CheckParams d;
  s.real("symmetry_tolerance").def(d.symmetry_tolerance).in(0, 1)
      .help("relative asymmetry above which a covariance input is rejected");
  s.real("psd_tolerance").def(d.psd_tolerance).in(0, 1)
      .help("relative negative LDL^T pivot below which Q is rejected as not positive semi-definite");
}

inline filters::CheckParams readFilterCheckParams(const ParamSet& p) {
  filters::CheckParams c;
  c.symmetry_tolerance = p.real("symmetry_tolerance");
  c.psd_tolerance = p.real("psd_tolerance");
  return c;
}

}  // namespace imanav

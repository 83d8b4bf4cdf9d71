#pragma once
// Cubature Kalman filter (Arasaratnam & Haykin 2009): third-degree
// spherical-radial rule, 2n points x +/- sqrt(n) L_j with equal weights 1/(2n).
#include "imanav/filters/sigma_point_filter.hpp"

namespace imanav::filters {

struct CkfParams {
  // The cubature rule has no tuning parameters. As UkfParams: eqs. (14)-(17)
  // in closed form for a measurement model z = d .* x.
  bool closed_form_linear_update = true;
  CheckParams checks;

  const char* validate() const { return checks.validate(); }
};

class Ckf : public SigmaPointFilter {
 public:
  // Throws std::invalid_argument if params.validate() fails.
  explicit Ckf(const CkfParams& params = {});

  std::string_view name() const override { return "ckf"; }
  const CkfParams& params() const { return params_; }

 protected:
  FilterStatus configure(int n) override;

 private:
  CkfParams params_;
};

}  // namespace imanav::filters

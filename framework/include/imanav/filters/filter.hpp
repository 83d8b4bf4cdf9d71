#pragma once
// Abstract estimator interface. Every call validates its inputs first and
// commits only on success: on ANY error the filter keeps its last good state
// and covariance bit-for-bit, and the returned FilterStatus says why.
// No call allocates on the heap for n <= kMaxState, m <= kMaxMeas.
#include <string_view>

#include "imanav/filters/models.hpp"
#include "imanav/filters/status.hpp"
#include "imanav/filters/types.hpp"

namespace imanav::filters {

class Filter {
 public:
  virtual ~Filter() = default;

  virtual std::string_view name() const = 0;

  // Initialise with mean x0 and covariance P0 (paper eq. 8). Sets the state
  // dimension n = x0.size(). P0 must be symmetric positive definite.
  virtual FilterStatus reset(const StateVector& x0, const StateMatrix& P0) = 0;

  // Time update over dt > 0 with additive process noise covariance Q (n x n,
  // symmetric positive semi-definite).
  virtual FilterStatus predict(const ProcessModel& model, const StateMatrix& Q, double dt) = 0;

  // Measurement update with z (m = model.dim()) and noise covariance R (m x m,
  // symmetric positive definite).
  virtual FilterStatus update(const MeasurementModel& model, const MeasVector& z,
                              const MeasMatrix& R) = 0;

  virtual const StateVector& state() const = 0;
  virtual StateMatrix covariance() const = 0;
  // Innovation z - zhat and its covariance S of the last successful update (for NIS).
  virtual const MeasVector& lastInnovation() const = 0;
  virtual const MeasMatrix& lastInnovationCovariance() const = 0;
  // Normalised innovation squared nu^T S^-1 nu of the last successful update
  // (0 before the first). The default factorises S; a filter that keeps its
  // factor overrides it.
  virtual double lastNis() const;

  // Closed-loop resets, e.g. zero the error state after feedback. Same size
  // as the current state; the covariance is kept or replaced.
  virtual FilterStatus setState(const StateVector& x) = 0;
  virtual FilterStatus setState(const StateVector& x, const StateMatrix& P) = 0;

  // Current state dimension n (0 before the first successful reset).
  int stateDim() const { return static_cast<int>(state().size()); }
};

}  // namespace imanav::filters

#pragma once
#include <optional>
#include <string>

#include <spdlog/logger.h>

// Node SDK: the parameters every estimator node shares, declared once (the
// schema drives validation, `imanav plugins` and docs/plugins.md) and read
// into the fusion library's configuration types.
#include "imanav/fusion/fault_detector.hpp"
#include "imanav/fusion/filter_factory.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/fusion/local_filter.hpp"
#include "imanav/fusion/vehicle_constraints.hpp"
#include "imanav/runtime/node.hpp"
#include "imanav/runtime/params.hpp"
#include "imanav/nodes/initial_state_params.hpp"

namespace imanav::nodes {

// filter, filter_params, calibration, noise: every node that runs an estimator.
void declareEstimatorParams(ParamSchema& s);
// The GNSS/INS filter's options (joint_filter, three_layer and the baselines).
void declareGnssParams(ParamSchema& s);
// Both of the above.
void declareCommonParams(ParamSchema& s);
// The GNSS/INS error state of the inertial baselines (docs/fusion.md,
// "Sensor error states"): error_states (navigation | biases | biases_scales),
// the sensor states' initial sigmas and scale-factor sigmas, and the GNSS
// antenna lever_arm in body_frame (rfu | frd), and covariance_interval.
void declareErrorStateParams(ParamSchema& s);
// local_filter in a layered graph whose joint filter has sensor states:
// error_states and the bias sigmas as the joint filter's; layerOneFilter()
// the local filter's config from them (fusion::withRelativeBiases).
void declareLayerOneSensorParams(ParamSchema& s);
fusion::LocalFilterConfig layerOneFilter(const ParamSet& p);
// covariance_interval when unset: the covariance propagated at 20 Hz (the
// outage RMSE of the simulated car drive and of the paper's flight is
// unchanged to the millimetre against every IMU step; docs/performance.md).
inline constexpr double kDefaultCovarianceInterval = 0.05;  // s
void applyErrorStateParams(const ParamSet& p, fusion::GnssInsConfig& g);
// One line for the log at start: the error state, its sigmas and the lever arm.
std::string describeErrorState(const fusion::GnssInsConfig& g);
// One line for the log at finish: the sensor errors removed from the samples.
std::string describeSensorCorrection(const fusion::SensorCorrection& c);
// Vehicle constraints of the inertial baselines (docs/fusion.md, "Vehicle
// constraints (ZUPT, NHC)"): zupt and its standstill detector, nhc, the
// mounting_rotation and the constraint point's nhc_lever_arm (in body_frame).
void declareVehicleConstraintParams(ParamSchema& s);
// Sets v when zupt or nhc is on (resets it otherwise).
void applyVehicleConstraintParams(const ParamSet& p, std::optional<fusion::VehicleConstraintsConfig>& v);
// One line for the log at start: what is enabled, with its parameters.
std::string describeVehicleConstraints(const std::optional<fusion::VehicleConstraintsConfig>& v);
// Per IMU epoch: a standstill start or end, a failed constraint update (the
// first `max_failures` of them; failures: the count including this step's).
void logConstraintStep(spdlog::logger& log, const fusion::VehicleConstraintStep& step, std::uint64_t failures,
                       std::uint64_t max_failures = 10);
// One line for the log at finish: the update counts.
std::string describeConstraintCounts(const fusion::VehicleConstraintCounts& c);
// Faulty-IMU detection (fault_detector.hpp): ima_compensation and three_layer.
void declareFaultParams(ParamSchema& s);

// reference_imu: layer 1's reference IMU (sec. II.B).
void declareReferenceImuParam(ParamSchema& s);
// Its value, checked against imu_count (ConfigError at the parameter).
int referenceImu(const NodeContext& ctx, int imu_count);

fusion::FaultConfig faultConfig(const ParamSet& p);
// The GNSS options that are set override the preset in g.
void applyGnssParams(const ParamSet& p, fusion::GnssInsConfig& g);

// A FilterFactory whose every call builds the `filter` plugin with
// `filter_params` (validated each time against that plugin's schema).
fusion::FilterFactory filterFactory(const NodeContext& ctx);

}  // namespace imanav::nodes

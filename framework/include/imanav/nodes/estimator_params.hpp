#pragma once
// Node SDK: the parameters every estimator node shares, declared once (the
// schema drives validation, `imanav plugins` and docs/plugins.md) and read
// into the fusion library's configuration types.
#include "imanav/fusion/fault_detector.hpp"
#include "imanav/fusion/filter_factory.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/runtime/node.hpp"
#include "imanav/runtime/params.hpp"

namespace imanav::nodes {

// filter, filter_params, calibration, noise: every node that runs an estimator.
void declareEstimatorParams(ParamSchema& s);
// The GNSS/INS filter's options (joint_filter, three_layer and the baselines).
void declareGnssParams(ParamSchema& s);
// Both of the above.
void declareCommonParams(ParamSchema& s);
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

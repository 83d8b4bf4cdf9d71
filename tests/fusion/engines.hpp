#pragma once
// Runs every engine of imanav::fusion over a test scenario.
#include "imanav/fusion/single_imu_engine.hpp"
#include "imanav/fusion/three_layer_engine.hpp"
#include "imanav/fusion/virtual_imu_engine.hpp"
#include "scenario.hpp"

namespace fusion_test {

Errors runThreeLayer(const Scenario& s, imanav::fusion::ThreeLayerEngine& engine);
Errors runThreeLayer(const Scenario& s, const imanav::fusion::ThreeLayerConfig& config);
Errors runSingle(const Scenario& s, imanav::fusion::FilterKind kind = imanav::fusion::FilterKind::kUkf);
Errors runVirtual(const Scenario& s);
// One array IMU (index i, full array noise) with the single GNSS/INS filter.
Errors runArrayImu(const Scenario& s, int i);

imanav::fusion::SingleImuConfig singleConfig(const imanav::nav::ImuNoiseModel& noise,
                                             imanav::fusion::FilterKind kind = imanav::fusion::FilterKind::kUkf);

}  // namespace fusion_test

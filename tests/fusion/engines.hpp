#pragma once
// Runs every engine of imanav::fusion over a test scenario.
#include "imanav/fusion/single_imu_engine.hpp"
#include "imanav/fusion/three_layer_engine.hpp"
#include "imanav/fusion/virtual_imu_engine.hpp"
#include <string>

#include "scenario.hpp"

namespace fusion_test {

// A filter plugin by name, as every node makes its filters (the built-in
// plugins, loaded once).
imanav::fusion::FilterFactory filterFactory(const std::string& plugin = "ukf");
// The presets with `filter` in every layer.
imanav::fusion::ThreeLayerConfig closedLoopPreset(const imanav::nav::ImuNoiseModel& noise, const std::string& filter = "ukf");
imanav::fusion::ThreeLayerConfig faithfulPreset(const imanav::nav::ImuNoiseModel& noise, const std::string& filter = "ukf");

Errors runThreeLayer(const Scenario& s, imanav::fusion::ThreeLayerEngine& engine);
Errors runThreeLayer(const Scenario& s, const imanav::fusion::ThreeLayerConfig& config);
Errors runSingle(const Scenario& s, const std::string& filter = "ukf");
Errors runVirtual(const Scenario& s);
// One array IMU (index i, full array noise) with the single GNSS/INS filter.
Errors runArrayImu(const Scenario& s, int i);

imanav::fusion::SingleImuConfig singleConfig(const imanav::nav::ImuNoiseModel& noise, const std::string& filter = "ukf");

}  // namespace fusion_test

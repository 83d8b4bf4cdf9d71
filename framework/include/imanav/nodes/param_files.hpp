#pragma once
// Files named by path parameters (node SDK): loading with failures turned
// into a ConfigError located at the parameter (the file's own
// file:line:column stays in the message), and the files every estimator
// node reads: the array calibration and the IMU noise model.
#include <exception>
#include <string>
#include <vector>

#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_noise.hpp"

#include "imanav/base/config_error.hpp"
#include "imanav/runtime/node.hpp"

namespace imanav::nodes {

template <class Load>
auto loadParamFile(const NodeContext& ctx, const std::string& param, const char* what, Load&& load) {
  const std::string path = ctx.resolvePath(param);
  try {
    return load(path);
  } catch (const std::exception& e) {
    throw ConfigError(ctx.params.where(param), "node '" + ctx.id + "': bad " + what + " file: " + e.what(),
                      "fix the file or point '" + param + "' at another one");
  }
}

// Calibration of IMUs 0..count-1 from the `calibration` file by the array
// extension rule (array_calibration.hpp); empty when the parameter is "".
std::vector<nav::ImuDeterministicErrors> loadArrayCalibration(const NodeContext& ctx, int count);

// The IMU stochastic model of the `noise` file.
nav::ImuNoiseModel loadNoise(const NodeContext& ctx);

}  // namespace imanav::nodes

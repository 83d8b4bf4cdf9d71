#include "imanav/nodes/param_files.hpp"

#include "imanav/io/nav_yaml.hpp"
#include "imanav/nodes/array_calibration.hpp"

namespace imanav::nodes {

std::vector<nav::ImuDeterministicErrors> loadArrayCalibration(const NodeContext& ctx, int count) {
  if (ctx.params.text("calibration").empty()) return {};
  const auto table = loadParamFile(ctx, "calibration", "calibration",
                                   [](const std::string& f) { return io::loadImuArrayCalibration(f); });
  return arrayErrors(table, count);
}

nav::ImuNoiseModel loadNoise(const NodeContext& ctx) {
  return loadParamFile(ctx, "noise", "noise", [](const std::string& f) { return io::loadImuNoiseModel(f); });
}

}  // namespace imanav::nodes

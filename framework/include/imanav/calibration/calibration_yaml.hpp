#pragma once
// Output of the calibration: the calibration YAML the pipelines consume
// (schema of configs/calibration/paper-table1.yaml, read by
// io::loadImuArrayCalibration) plus, per triad, a `std` map and a top-level
// `calibration_report` (per-position residual RMS, flags, warnings).
#include <filesystem>
#include <string>

#include "imanav/calibration/calibrator.hpp"

namespace imanav::calibration {

std::string calibrationYaml(const CalibrationResult& result);
void writeCalibrationYaml(const std::filesystem::path& file, const CalibrationResult& result);

// A known calibration in the same schema (no std, no report), e.g. a simulation's truth.
std::string arrayCalibrationYaml(const nav::ImuArrayCalibration& calibration, const std::string& comment);
void writeArrayCalibrationYaml(const std::filesystem::path& file, const nav::ImuArrayCalibration& calibration,
                               const std::string& comment);

}  // namespace imanav::calibration

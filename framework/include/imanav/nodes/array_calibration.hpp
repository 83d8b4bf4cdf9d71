#pragma once
// The true deterministic errors of an array of any size from a calibration
// table (e.g. configs/calibration/paper-table1.yaml, 5 IMUs), shared by
// sim_ima (which applies them) and strapdown (which removes them).
//
// Extension rule for an array larger than the table (M IMUs in the file):
//  - IMU k < M is the table's IMU k;
//  - IMU k >= M: with M == 1, a copy of the table's IMU 0; otherwise every
//    component (scale, non-orthogonality, bias of both triads; misalignment
//    over the non-reference IMUs) is drawn from a normal distribution with
//    the table's per-component mean and sample standard deviation, using a
//    GaussianRng seeded by k alone (deriveSeed(kCalibrationStream, k)).
//    The draw does not depend on the run's noise seed: the errors are a
//    property of the hardware, and strapdown can rebuild them from the file
//    and the IMU index. Mounting rotation: identity.
#include <cstdint>
#include <string>
#include <vector>

#include "imanav/nav/imu_config.hpp"

namespace imanav::nodes {

inline constexpr std::uint64_t kCalibrationStream = 0xCA11B8A7E5ull;

// SplitMix64 of (base, stream): decorrelated seeds for independent streams.
std::uint64_t deriveSeed(std::uint64_t base, std::uint64_t stream);

// Errors of IMU `index` of an array built from `table` by the rule above.
nav::ImuDeterministicErrors arrayImuErrors(const nav::ImuArrayCalibration& table, int index);

std::vector<nav::ImuDeterministicErrors> arrayErrors(const nav::ImuArrayCalibration& table, int count);

}  // namespace imanav::nodes

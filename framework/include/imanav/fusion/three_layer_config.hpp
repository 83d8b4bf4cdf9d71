#pragma once
// Configuration of the three-layer engine. Two presets:
//  faithfulConfig():   the faithful reading of the paper (as printed), made to run: open
//      loop, eq. (22) over s != reference, eq. (21) offset held between GNSS
//      epochs, 6-state joint filter (eq. 24) whose measurement (eq. 26) then
//      no longer contains the GNSS (docs/paper-mapping.md);
//  closedLoopConfig(): the working interpretation: eq. (22) as the array
//      centroid, the GNSS enters through the joint filter (eq. 26, whose raw
//      innovation is the eq. 21 offset), 9-state joint filter, and its
//      estimate is fed back at every GNSS epoch: every IMU's mechanization
//      is reset to the fused solution and the local filters restart.
#include <vector>

#include "imanav/fusion/compensation_layer.hpp"
#include "imanav/fusion/filter_factory.hpp"
#include <optional>

#include "imanav/fusion/joint_layer.hpp"
#include "imanav/nav/alignment.hpp"
#include "imanav/fusion/local_layer.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::fusion {

enum class Interpretation { kFaithful, kClosedLoop };

const char* toString(Interpretation i);

struct ThreeLayerConfig {
  Interpretation interpretation = Interpretation::kClosedLoop;
  int imu_count = 5;      // S + 1, at most kMaxImus
  int reference_imu = 0;  // sec. II.B: any IMU may be the reference
  // Stochastic model of one array IMU; the filters' Q are derived from it.
  nav::ImuNoiseModel imu_noise;
  double local_bias_window = 1.0;  // s, Q of layer 1 (process_noise.hpp)
  double joint_bias_window = 10.0; // s, Q of layer 3
  LocalFilterConfig local;         // noise derived by LocalLayer; relative bias states with joint's (localLayer())
  CompensationConfig compensation;
  GnssInsConfig joint;             // noise derived by JointLayer
  FaultConfig fault;
  bool switch_reference = true;  // CompensationLayerConfig::switch_reference
  // Closed loop: the IMU solutions are re-centred on the fused solution at
  // every GNSS epoch and at least every recentre_period seconds.
  double recentre_period = 1.0;
  FilterFactory local_filter;  // one per IMU (the reference may switch); must be set
  FilterFactory joint_filter;  // must be set
  // Optional calibration (eq. 1 parameters per IMU): if not empty, raw data
  // are calibrated with nav::ImuCalibrator; empty: data already calibrated.
  std::vector<nav::ImuDeterministicErrors> calibration;
  // Set: without initialize(), the engine aligns itself on the mean sample
  // of the array and the fixes (nav/alignment.hpp) and starts every IMU at
  // the end of the alignment (at the IMU: joint.lever_arm), its gyro bias
  // removed from every sample.
  std::optional<nav::AlignmentConfig> alignment;

  // "" if usable, else the reason.
  const char* validate() const;

  // The configuration of each layer.
  LocalLayerConfig localLayer() const;
  CompensationLayerConfig compensationLayer() const;
  JointLayerConfig jointLayer() const;
};

// Layer 1's filter with sensor states in layer 3 (joint): the IMUs' biases
// relative to the reference, the difference of two IMUs' (sqrt(2) x one
// IMU's sigmas); `local` as given without, or if it has its own.
LocalFilterConfig withRelativeBiases(LocalFilterConfig local, const SensorStateConfig& joint);

ThreeLayerConfig faithfulConfig(const nav::ImuNoiseModel& noise, int imu_count = 5);
ThreeLayerConfig closedLoopConfig(const nav::ImuNoiseModel& noise, int imu_count = 5);

}  // namespace imanav::fusion

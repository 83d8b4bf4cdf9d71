#pragma once
// The whole positioning system of Fig. 2 in one object (KF-GINS style
// driver), composed of the same layer classes the layer node plugins run:
//   addImu(samples of all IMUs at epoch k) -> mechanization of every IMU,
//     LocalLayer per s != reference (layer 1), CompensationLayer (layer 2:
//     fault decisions, eq. 22, at the epoch of a fix eq. 21, eq. 23),
//     JointLayer (layer 3: eq. 25 about Y*_IMA, at the epoch of a fix the
//     eq. 26 update, eqs. 27-28, and in the closed-loop interpretation the
//     feedback that re-centres every mechanization and local filter);
//   addGnss(fix) -> held until the IMU epoch with t >= fix.t, or processed
//     at once if that epoch was the last one added.
// Unlike the layered graph, it can switch to another reference IMU when the
// reference is isolated. Everything is sized at construction; addImu/addGnss
// do not allocate.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "imanav/fusion/compensation_layer.hpp"
#include "imanav/fusion/joint_layer.hpp"
#include "imanav/fusion/local_layer.hpp"
#include "imanav/fusion/three_layer_config.hpp"
#include "imanav/nav/strapdown.hpp"

namespace imanav::fusion {

// Per-layer outputs of the last epoch (for metrics and plugins).
struct LayerOutputs {
  Timestamp t = 0;
  nav::NavState ima_fused;        // Y_IMA hat, eq. (22) (no GNSS)
  nav::NavState ima_compensated;  // Y*_IMA, eq. (23)
  nav::NavState solution;         // Y*, eqs. (27)-(28)
  Vector6d raw_offset = Vector6d::Zero();      // last dY of eq. (21)
  Vector6d applied_offset = Vector6d::Zero();  // dY used in eq. (23)
  Vector9d joint_error = Vector9d::Zero();     // X' hat before feedback (9 layout)
  int included_imus = 0;
};

enum class EngineStatus { kOk, kPrimed, kNotInitialized, kBadInput, kReferenceFailure };
const char* toString(EngineStatus s);

class ThreeLayerEngine {
 public:
  // Throws std::invalid_argument if config.validate() fails.
  explicit ThreeLayerEngine(ThreeLayerConfig config);

  const ThreeLayerConfig& config() const { return config_; }

  // All IMUs and filters start from `initial` (aligned array, eq. 8); the
  // joint filter's P'(0) from its config, or from sigma when given.
  void initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma = std::nullopt);
  bool initialized() const { return initialized_; }
  // What the alignment did (config.alignment), once it has initialised the engine.
  const std::optional<nav::AlignmentResult>& alignment() const { return aligned_; }
  // The alignment under way (null once it has completed, or without an alignment config).
  const nav::InitialAlignment* aligner() const { return aligner_ ? &*aligner_ : nullptr; }

  // One sample per IMU, all with the same time stamp, samples[i].imu_index
  // ignored (position in the span is the IMU index).
  EngineStatus addImu(std::span<const nav::ImuMeasurement> samples);

  // Processed at the IMU epoch with t >= fix.t (immediately if that epoch
  // was the last one added); kPending until then.
  GnssDecision addGnss(const nav::GnssMeasurement& fix);

  const nav::NavState& solution() const { return out_.solution; }
  const LayerOutputs& layers() const { return out_; }
  const GnssDecision& lastGnssDecision() const { return last_gnss_; }
  int gnssAccepted() const { return static_cast<int>(joint_.accepted()); }
  int gnssRejected() const { return static_cast<int>(joint_.rejected()); }

  int imuCount() const { return n_; }
  const ImuHealth& health(int i) const { return array_.health(i); }
  const nav::NavState& imuSolution(int i) const { return strapdown_[static_cast<std::size_t>(i)].state(); }
  // The current reference IMU (switched if the configured one is isolated).
  int referenceImu() const { return array_.reference(); }
  // Layer 1 of IMU i (not stepped while i is the reference).
  const LocalLayer& localLayer(int i) const { return local_[static_cast<std::size_t>(i)]; }
  const CompensationLayer& compensationLayer() const { return array_; }
  const JointLayer& jointLayer() const { return joint_; }
  // With sensor states in layer 3: the common sensor errors removed from
  // every IMU's calibrated sample (the joint filter estimates them for the
  // array's mean sample; layer 1 sees only the differences).
  const SensorCorrection& sensorCorrection() const { return correction_; }

 private:
  void runLocalLayer();
  void switchReference();
  void fuseAndPredict(double dt);
  void finishUpdate(const nav::NavState& y_star_ima, const GnssDecision& d);
  void feedback(const nav::NavState& fused);
  void alignOn(const nav::GnssMeasurement& fix);
  void startFromAlignment();

  ThreeLayerConfig config_;
  int n_;
  std::vector<nav::Strapdown> strapdown_;
  std::vector<nav::ImuCalibrator> calibrators_;
  std::vector<LocalLayer> local_;
  CompensationLayer array_;
  JointLayer joint_;
  std::vector<nav::ImuMeasurement> sample_;  // calibrated samples of the epoch
  SensorCorrection correction_;  // alignment gyro bias, then layer 3's sensor states
  bool sensor_states_ = false;
  std::optional<nav::InitialAlignment> aligner_;
  std::optional<nav::AlignmentResult> aligned_;
  std::vector<nav::ImuMeasurement> last_raw_;  // the epoch the alignment ended on, for priming
  std::optional<nav::GnssMeasurement> align_fix_;  // a fix after the last aligning epoch, until the next one
  Timestamp aligned_epoch_ = -1;                   // the last epoch given to the alignment
  std::vector<nav::NavState> nav_;           // solutions at this epoch
  LayerOutputs out_;
  GnssDecision last_gnss_;
  bool initialized_ = false;
  bool primed_ = false;
  bool reference_switched_ = false;  // layer 1 restarts against the new reference at its next step
  Timestamp t_ = 0;
};

}  // namespace imanav::fusion

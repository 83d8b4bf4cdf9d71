#pragma once
// The whole positioning system of Fig. 2 (KF-GINS style driver):
//   addImu(samples of all IMUs at epoch k) -> mechanization of every IMU,
//     layer 1 (LocalFilter per s != reference), fault checks, layer 2
//     (ImaCompensation::fuse, eq. 22; at the epoch of a fix also eq. 21),
//     joint-filter prediction about Y*_IMA (eq. 23), at the epoch of a fix
//     the eq. (26) update, eqs. (27)-(28), and in the closed-loop
//     interpretation the feedback;
//   addGnss(fix) -> held until the IMU epoch with t >= fix.t.
// Everything is sized at construction; addImu/addGnss do not allocate.
#include <memory>
#include <string>
#include <span>
#include <vector>

#include "imanav/fusion/compensation.hpp"
#include "imanav/fusion/fault_detector.hpp"
#include "imanav/fusion/joint_filter.hpp"
#include "imanav/fusion/local_filter.hpp"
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

  // All IMUs and filters start from `initial` (aligned array, eq. 8).
  void initialize(const nav::NavState& initial);

  // One sample per IMU, all with the same time stamp, samples[i].imu_index
  // ignored (position in the span is the IMU index).
  EngineStatus addImu(std::span<const nav::ImuMeasurement> samples);

  // Processed at the IMU epoch with t >= fix.t (immediately if that epoch
  // was the last one added); kPending until then.
  GnssDecision addGnss(const nav::GnssMeasurement& fix);

  const nav::NavState& solution() const { return out_.solution; }
  const LayerOutputs& layers() const { return out_; }
  const GnssDecision& lastGnssDecision() const { return last_gnss_; }
  int gnssAccepted() const { return gnss_accepted_; }
  int gnssRejected() const { return gnss_rejected_; }

  int imuCount() const { return n_; }
  const ImuHealth& health(int i) const { return health_[static_cast<std::size_t>(i)]; }
  const nav::NavState& imuSolution(int i) const { return strapdown_[static_cast<std::size_t>(i)].state(); }
  // The current reference IMU (switched if the configured one is isolated).
  int referenceImu() const { return ref_; }
  // Layer-1 filter of IMU i (unused while i is the reference).
  const LocalFilter* localFilter(int i) const { return local_[static_cast<std::size_t>(i)].get(); }
  Vector9d localEstimate(int i) const { return xhat_[static_cast<std::size_t>(i)]; }
  const ImaCompensation& compensation() const { return compensation_; }
  const JointFilter& jointFilter() const { return *joint_; }

 private:
  void runLocalLayer(double dt);
  void fuseAndPredict(double dt, const nav::GnssMeasurement* fix);
  void updateOffset(const nav::GnssMeasurement& fix);
  void processGnss(const nav::GnssMeasurement& fix);
  void jointUpdate(const nav::GnssMeasurement& fix);
  void feedback();
  void switchReference();
  void computeFusedSample();

  ThreeLayerConfig config_;
  int n_;
  int ref_;
  std::vector<nav::Strapdown> strapdown_;
  std::vector<nav::ImuCalibrator> calibrators_;
  std::vector<std::unique_ptr<LocalFilter>> local_;
  std::vector<nav::ImuMeasurement> sample_;      // calibrated samples of the epoch
  std::vector<nav::NavState> prev_nav_;          // solutions at the previous epoch
  std::vector<nav::NavState> nav_;               // solutions at this epoch
  std::vector<Vector9d> xhat_;                   // layer-1 estimates (0 for the reference)
  std::vector<Vector9d> metric_;                 // H X hat for the fault test
  std::unique_ptr<bool[]> included_;
  std::unique_ptr<bool[]> local_ok_;             // layer-1 outcome of the epoch
  std::vector<double> local_nis_;
  std::vector<ImuHealth> health_;
  FaultDetector faults_;
  ImaCompensation compensation_;
  std::unique_ptr<JointFilter> joint_;
  nav::ImuMeasurement fused_sample_;
  nav::NavState joint_prev_nominal_;
  LayerOutputs out_;
  GnssDecision last_gnss_;
  nav::GnssMeasurement pending_;
  bool has_pending_ = false;
  bool initialized_ = false;
  bool primed_ = false;
  Timestamp t_ = 0;
  Timestamp last_recentre_ = 0;
  int gnss_accepted_ = 0;
  int gnss_rejected_ = 0;
};

}  // namespace imanav::fusion

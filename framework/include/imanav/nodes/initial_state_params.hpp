#pragma once
// Node SDK: an initial navigation state given in a node's parameters, in the
// user's frames (docs/fusion.md, "Initialisation without truth"):
//   initial_latitude, initial_longitude, initial_height   e.g. "30.52 deg", "25 m"
//   initial_velocity [3]          in nav_frame (enu: E N U | ned: N E D), m/s
//   initial_attitude [3]          roll, pitch, yaw: the same numbers in ENU/RFU
//                                 (eq. 4) and NED/FRD (KF-GINS), yaw clockwise from north
//   initial_position_sigma [3]    in nav_frame, m
//   initial_attitude_sigma [3]    roll, pitch, yaw
// Unit strings are converted once here, e.g. [0.5 deg, -1 deg, 30 deg].
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/nav/alignment.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/runtime/node.hpp"
#include "imanav/runtime/params.hpp"

namespace imanav::nodes {

void declareInitialStateParams(ParamSchema& s);

// Where a GNSS/INS node's initial state comes from (parameter
// `initialization`, docs/fusion.md "Initialisation without truth"): the
// `init` input, the initial_* parameters, or the alignment on the data;
// `auto`: input if init is connected, else config if initial_latitude is
// given, else align. Declares initialization, alignment_speed,
// alignment_gyro_bias and the initial_* parameters.
void declareInitializationParams(ParamSchema& s);

struct Initialization {
  std::string mode;                                 // input | config | align
  std::optional<nav::NavState> state;               // config: the state at t = 0
  std::optional<fusion::InitialUncertainty> sigma;  // config: its 1 sigma
  std::optional<nav::AlignmentConfig> alignment;    // align
};

// The node's choice, checked against its wiring (a ConfigError at build time,
// so `imanav validate` reports it). filter: the preset sigmas for unset ones.
Initialization initialization(const NodeContext& ctx, const fusion::GnssInsConfig& filter);

// At finish(): throws unless the node was initialised, saying why for each
// choice (an alignment that never completed, with what `aligner` saw when
// given; an init input that sent nothing).
void requireInitialized(bool initialized, const Initialization& how, const char* plugin, const std::string& id,
                        const nav::InitialAlignment* aligner = nullptr);

// A list parameter of exactly 3 values (ConfigError at it with the hint otherwise).
const std::vector<double>& threeValues(const ParamSet& p, const std::string& name, const std::string& hint);
// Euler angles from a [roll, pitch, yaw] parameter.
nav::EulerAngles eulerParam(const ParamSet& p, const std::string& name);
// A 3-vector parameter given in nav_frame, as E N U (fallback when unset).
Eigen::Vector3d navFrameVector(const ParamSet& p, const std::string& name, const Eigen::Vector3d& fallback);
// A 1-sigma position parameter given in nav_frame, as E N U magnitudes.
Eigen::Vector3d enuSigmaParam(const ParamSet& p, const std::string& name, const Eigen::Vector3d& fallback);
// A [roll, pitch, yaw] 1-sigma as the error state's tilts about E, N, U: the
// horizontal tilts both take the larger of the roll and pitch sigmas (their
// axes turn with the heading), the vertical one the yaw sigma.
Eigen::Vector3d eulerSigmaParam(const ParamSet& p, const std::string& name, const Eigen::Vector3d& fallback);

}  // namespace imanav::nodes

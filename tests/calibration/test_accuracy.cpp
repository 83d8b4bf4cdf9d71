// Recovery of the Table 1 parameters from simulated icosahedron sessions
// with the MEMS noise of configs/calibration/mems-noise.yaml, several seeds.
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace imanav::calibration;

TEST_CASE("calibration: Table 1 errors recovered from an icosahedron session, 4 seeds", "[accuracy]") {
  GroupErrors worst_eff, worst_nom;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const SimulatedSession sim = simulateSession(calib_test::table1Config(seed));
    const CalibrationResult r = calibrateArray(sim.session);
    CHECK(r.used_positions == 20);
    CHECK(r.used_rotations == 19);
    CHECK(r.frame_from_normals);
    const GroupErrors eff = compareCalibrations(r.estimate, sim.effective);
    const GroupErrors nom = compareCalibrations(r.estimate, sim.truth);
    WARN("seed " << seed << " vs effective truth " << groupErrorsJson(eff));
    WARN("seed " << seed << " vs Table 1        " << groupErrorsJson(nom));
    for (const auto& [k, v] : eff) worst_eff[k] = std::max(worst_eff[k], v);
    for (const auto& [k, v] : nom) worst_nom[k] = std::max(worst_nom[k], v);
  }
  // Scale factors, rotations (dA of the reference, dA + xi of the others)
  // and biases of the static-mean ("effective") truth: the estimator itself.
  // Measured worst over these seeds: accel scale 8.2e-5 (limited by the
  // 0.1 mg Gauss-Markov bias drifting during the session, modelled to first
  // order), gyro scale 9.9e-5, rotations 1.2e-4 rad, accel bias 2.8e-4 m/s^2,
  // gyro bias 1.4e-5 rad/s.
  CHECK(worst_eff["accel_scale"] < 2e-4);
  CHECK(worst_eff["gyro_scale"] < 2e-4);
  CHECK(worst_eff["accel_nonorth"] < 1e-4);
  CHECK(worst_eff["gyro_nonorth"] < 2e-4);
  CHECK(worst_eff["misalignment"] < 2e-4);
  CHECK(worst_eff["accel_bias"] < 1e-3);
  CHECK(worst_eff["gyro_bias"] < 1e-4);
  // Against the Table 1 biases the in-run bias instability of the noise model
  // (accel 0.1 mg = 1e-3 m/s^2, gyro 10 deg/h = 4.8e-5 rad/s, 1 sigma) adds an
  // error no calibration can remove.
  CHECK(worst_nom["accel_bias"] < 5e-3);
  CHECK(worst_nom["gyro_bias"] < 3e-4);
  WARN("worst over seeds vs effective " << groupErrorsJson(worst_eff) << "\nvs Table 1 " << groupErrorsJson(worst_nom));
}

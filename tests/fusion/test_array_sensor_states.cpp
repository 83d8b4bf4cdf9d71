// Layer 3 with sensor error states (the joint filter's 15 states for the
// array's mean sample, fed back into every IMU): a simulated array drive of
// five uncalibrated MEMS IMUs with independent turn-on biases (car_drive.hpp
// course and fixes) through the closed-loop three-layer engine, against one
// IMU of the array with the same 15-state GNSS/INS, inside ten 15 s outages.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "car_drive.hpp"
#include "engines.hpp"
#include "imanav/fusion/three_layer_config.hpp"
#include "imanav/nav/earth.hpp"

using namespace imanav;
using namespace imanav::fusion;
using namespace fusion_test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;
constexpr double kMg = 9.80665e-3;
constexpr int kArray = 5;

// Independent turn-on biases per IMU, of the car drive's magnitude.
std::vector<std::vector<nav::ImuMeasurement>> arraySamples(const CarDrive& d, std::uint64_t seed) {
  GaussianRng rng(seed * 104729 + 3);
  std::vector<std::vector<nav::ImuMeasurement>> out(kArray);
  for (int i = 0; i < kArray; ++i) {
    nav::ImuDeterministicErrors e;
    e.gyro.bias = Eigen::Vector3d(rng(), rng(), rng()) * 200.0 * kDegPerHour;
    e.accel.bias = Eigen::Vector3d(rng(), rng(), rng()) * 5.0 * kMg;
    nav::ImuSimulator imu(e, d.noise, seed * 31 + static_cast<std::uint64_t>(i));
    out[i].reserve(d.truth.size());
    for (std::size_t k = 0; k < d.truth.size(); ++k) {
      nav::ImuMeasurement m;
      m.t = d.truth[k].nav.t;
      m.gyro = d.truth[k].w_ib_b;
      m.accel = d.truth[k].f_b;
      out[i].push_back(k == 0 ? nav::applyDeterministicErrors(m, e) : imu.apply(m, 0.01));
    }
  }
  return out;
}

bool inOutage(double t) { return inWindows(carDriveOutages(), t); }

// Horizontal RMSE inside the outages of `solution(k)` after feeding epoch k.
template <class Step, class Fix>
double outageRmse(const CarDrive& d, Step&& step, Fix&& fix) {
  double sum = 0.0;
  std::size_t n = 0, gi = 0;
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    const nav::NavState& x = step(k);
    const nav::NavState& truth = d.truth[k].nav;
    if (k > 0 && inOutage(toSeconds(truth.t))) {
      sum += nav::llhDeltaToEnu(truth.llh, x.llh - truth.llh).head<2>().squaredNorm();
      ++n;
    }
    const Timestamp next = k + 1 < d.truth.size() ? d.truth[k + 1].nav.t : truth.t + 1;
    while (gi < d.gnss.size() && d.gnss[gi].t < next) {
      const nav::GnssMeasurement& f = d.gnss[gi++];
      if (!inOutage(toSeconds(f.t))) fix(f);
    }
  }
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace

TEST_CASE("sensor states in layer 3: the array beats one of its IMUs inside outages", "[fusion][sensor_states][array]") {
  double ratio_sum = 0.0;
  int seeds = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    CarDriveOptions o{seed};
    o.scale_errors = false;
    const CarDrive d = makeCarDrive(o);
    const auto imus = arraySamples(d, seed);

    ThreeLayerConfig c = closedLoopPreset(d.noise);
    c.imu_count = kArray;
    c.joint.sensors.states = SensorStates::kBiases;
    c.joint.lever_arm = d.lever_arm;
    // Fault detection on (the preset): layer 1 models the IMUs' relative
    // biases, so their turn-on biases, hundreds of deg/h apart, are no faults
    // (without those states three of the five were isolated).
    ThreeLayerEngine engine(c);
    engine.initialize(d.truth.front().nav);
    std::array<nav::ImuMeasurement, kArray> epoch;
    const double array_rmse = outageRmse(
        d,
        [&](std::size_t k) -> const nav::NavState& {
          for (int i = 0; i < kArray; ++i) epoch[i] = imus[i][k];
          engine.addImu(std::span<const nav::ImuMeasurement>(epoch.data(), kArray));
          return engine.solution();
        },
        [&](const nav::GnssMeasurement& f) { engine.addGnss(f); });

    SingleImuConfig s = singleConfig(d.noise);
    s.filter.sensors.states = SensorStates::kBiases;
    s.filter.lever_arm = d.lever_arm;
    SingleImuEngine single(s);
    single.initialize(d.truth.front().nav);
    const double single_rmse = outageRmse(
        d,
        [&](std::size_t k) -> const nav::NavState& {
          single.addImu(imus[0][k]);
          return single.solution();
        },
        [&](const nav::GnssMeasurement& f) { single.addGnss(f); });
    INFO("seed " << seed << ": outage horizontal RMSE three-layer " << array_rmse << " m, one IMU " << single_rmse
                 << " m, ratio " << array_rmse / single_rmse << "; IMUs included " << engine.layers().included_imus);
    CHECK(engine.layers().included_imus == kArray);
    CHECK(std::isfinite(array_rmse));
    // One seed's ratio is sensitive to rounding: seed 3 gives 0.81 built by
    // GCC -O3 and 1.07 by clang -O1 (the sanitizer build) on the same data
    // (no uninitialised reads: valgrind is clean). The claim is the mean
    // over the seeds below; per seed the array is not much worse.
    CHECK(array_rmse < 1.25 * single_rmse);
    ratio_sum += array_rmse / single_rmse;
    ++seeds;
  }
  INFO("mean ratio " << ratio_sum / seeds << " (ideal 1/sqrt(5) = 0.45)");
  CHECK(ratio_sum / seeds < 0.9);
}

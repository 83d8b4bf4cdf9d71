// GNSS fixes at their own times (fusion/pending_fix.hpp fixAtEpoch): a fix
// stamped between IMU epochs is carried to the epoch after it.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "imanav/fusion/pending_fix.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;

TEST_CASE("fixAtEpoch carries a fix stamped between epochs to the next epoch", "[fusion][gnss]") {
  nav::MotionDefinition d;
  d.imu_rate = 100.0;
  d.initial_llh = Eigen::Vector3d(0.53, 1.99, 30.0);
  d.initial_speed = 15.0;
  nav::MotionSegment turn{nav::SegmentType::kTurn, 20.0};
  turn.heading_change = std::numbers::pi / 2;
  d.segments.push_back(turn);
  const auto truth = nav::generateTrajectory(d);
  double worst_moved = 0.0, worst_late = 0.0, worst_own = 0.0;
  for (std::size_t k = 10; k + 1 < truth.size(); k += 37) {
    // A fix at 6.3 ms after epoch k (true state interpolated there), used at epoch k + 1.
    const double a = 0.63;
    nav::GnssMeasurement fix;
    fix.t = truth[k].nav.t + 6'300'000;
    fix.llh = (1 - a) * truth[k].nav.llh + a * truth[k + 1].nav.llh;
    fix.vel_enu = (1 - a) * truth[k].nav.vel_enu + a * truth[k + 1].nav.vel_enu;
    const nav::NavState& epoch = truth[k + 1].nav;
    auto metres = [&](const Eigen::Vector3d& llh) { return nav::llhDeltaToEnu(epoch.llh, llh - epoch.llh).norm(); };
    worst_late = std::max(worst_late, metres(fix.llh));
    fix.has_velocity = false;  // carried with the solution's velocity
    worst_moved = std::max(worst_moved, metres(fusion::fixAtEpoch(fix, epoch).llh));
    fix.has_velocity = true;   // carried with its own
    worst_own = std::max(worst_own, metres(fusion::fixAtEpoch(fix, epoch).llh));
    CHECK(fusion::fixAtEpoch(fix, epoch).t == fix.t);
  }
  INFO("used late: " << worst_late << " m, carried: " << worst_moved << " m / " << worst_own << " m");
  CHECK(worst_late > 0.05);   // 15 m/s x 3.7 ms
  CHECK(worst_moved < 1e-3);
  CHECK(worst_own < 1e-3);

  nav::GnssMeasurement on_epoch;
  on_epoch.t = truth[5].nav.t;
  on_epoch.llh = truth[5].nav.llh;
  on_epoch.vel_enu = Eigen::Vector3d(100.0, 0.0, 0.0);
  CHECK(fusion::fixAtEpoch(on_epoch, truth[5].nav).llh == on_epoch.llh);  // bit for bit
}

// nav_writer's rtklib_pos format: io::RtklibPosWriter. The standard
// deviations come from the solution's covariance (position block [dL dlambda
// dh] converted to ENU metres, velocity block ENU), 0 without one.
#include "imanav/nav/geodetic.hpp"
#include "nav_file.hpp"

namespace imanav::nav_writer {

namespace {

class RtklibFile final : public OneRecordPerTime {
 public:
  RtklibFile(const std::string& path, const RtklibFileOptions& options)
      : quality_(options.quality), writer_(path, options.writer) {}

 protected:
  void writeRecord(const NavSolution& n) override {
    io::RtklibSolution s;
    s.t = n.header.t;
    s.llh = n.llh;
    s.vel_enu = n.vel_enu;
    if (n.flags & kNavHasCovariance) {
      s.pos_cov_enu = nav::llhCovarianceToEnu(n.llh, n.covariance.block<3, 3>(6, 6));
      s.vel_cov_enu = n.covariance.block<3, 3>(3, 3);
    }
    s.quality = quality_;
    writer_.write(s);
  }
  void closeFile() override { writer_.close(); }

 private:
  int quality_;
  io::RtklibPosWriter writer_;
};

}  // namespace

std::unique_ptr<OneRecordPerTime> openRtklibFile(const std::string& path, const RtklibFileOptions& options) {
  return std::make_unique<RtklibFile>(path, options);
}

}  // namespace imanav::nav_writer

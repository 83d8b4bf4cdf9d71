// nav_writer's kfgins_nav format: io::KfGinsNavWriter (navresult.nav).
#include "imanav/io/kfgins.hpp"
#include "nav_file.hpp"

namespace imanav::nav_writer {

namespace {

class KfGinsFile final : public OneRecordPerTime {
 public:
  KfGinsFile(const std::string& path, Timestamp epoch_gps) : writer_(path, io::KfGinsNavWriterOptions{epoch_gps}) {}

 protected:
  void writeRecord(const NavSolution& n) override {
    nav::NavState s;
    s.t = n.header.t;
    s.q_nb = n.q_nb;
    s.vel_enu = n.vel_enu;
    s.llh = n.llh;
    writer_.write(s);
  }
  void closeFile() override { writer_.close(); }

 private:
  io::KfGinsNavWriter writer_;
};

}  // namespace

std::unique_ptr<OneRecordPerTime> openKfGinsFile(const std::string& path, Timestamp epoch_gps) {
  return std::make_unique<KfGinsFile>(path, epoch_gps);
}

}  // namespace imanav::nav_writer

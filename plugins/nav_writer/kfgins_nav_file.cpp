// nav_writer's kfgins_nav format: io::KfGinsNavWriter (navresult.nav).
#include "imanav/io/kfgins.hpp"
#include "imanav/nodes/conversions.hpp"
#include "nav_file.hpp"

namespace imanav::nav_writer {

namespace {

class KfGinsFile final : public OneRecordPerTime {
 public:
  KfGinsFile(const std::string& path, Timestamp epoch_gps) : writer_(path, io::KfGinsNavWriterOptions{epoch_gps}) {}

 protected:
  void writeRecord(const NavSolution& n) override { writer_.write(nodes::toState(n)); }
  void closeFile() override { writer_.close(); }

 private:
  io::KfGinsNavWriter writer_;
};

}  // namespace

std::unique_ptr<OneRecordPerTime> openKfGinsFile(const std::string& path, Timestamp epoch_gps) {
  return std::make_unique<KfGinsFile>(path, epoch_gps);
}

}  // namespace imanav::nav_writer

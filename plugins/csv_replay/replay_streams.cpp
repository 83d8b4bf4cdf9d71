#include "replay_streams.hpp"

#include <filesystem>
#include <set>

#include "imanav/base/config_error.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/imu_csv.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/rtklib.hpp"

namespace imanav::sources {

namespace {

namespace fs = std::filesystem;
namespace io = imanav::io;

std::string requiredPath(const NodeContext& ctx, const std::string& param, const std::string& why) {
  if (ctx.params.text(param).empty()) {
    throw ConfigError(ctx.params.where(param).known() ? ctx.params.where(param) : ctx.location,
                      "node '" + ctx.id + "': parameter '" + param + "' is required " + why,
                      "set " + param + ": PATH (relative to the graph file)");
  }
  return ctx.resolvePath(param);
}

template <class Reader>
std::function<std::optional<nav::GnssMeasurement>()> gnssStream(std::shared_ptr<Reader> reader) {
  return [reader] { return reader->next(); };
}

std::function<std::optional<nav::GnssMeasurement>()> openGnss(const NodeContext& ctx, const std::string& kind,
                                                              const std::string& file, double nominal_rate) {
  const auto& p = ctx.params;
  if (kind == "rtklib") {
    io::RtklibPosOptions o;
    if (p.integer("gps_week") >= 0) o.epoch_gps = io::gpsTimeFromWeekSeconds(p.integer("gps_week"), fromSeconds(p.real("epoch_s")));
    return gnssStream(std::make_shared<io::RtklibPosReader>(file, o));
  }
  if (kind == "kfgins") {
    io::KfGinsGnssOptions o;
    o.epoch_s = p.real("epoch_s");
    return gnssStream(std::make_shared<io::KfGinsGnssReader>(file, o));
  }
  io::ValidationOptions v = io::ValidationOptions::forGnss();
  if (nominal_rate > 0) v.nominal_interval_s = 1.0 / nominal_rate;
  return gnssStream(std::make_shared<io::DatasetGnssFileReader>(file, v));
}

std::string gnssKind(const NodeContext& ctx) {
  const std::string& g = ctx.params.text("gnss_format");
  if (g != "auto") return g;
  const std::string& f = ctx.params.text("format");
  if (f == "kfgins") return "kfgins";
  if (f == "dataset") return "dataset";
  return "rtklib";
}

void openDataset(const NodeContext& ctx, ReplayStreams& s) {
  const fs::path folder = requiredPath(ctx, "path", "for format dataset (the dataset folder)");
  io::DatasetMeta meta = io::readDatasetMeta(io::datasetMetaFile(folder));
  const int wanted = static_cast<int>(ctx.params.integer("imu_count"));
  if (wanted > meta.imu_count) {
    throw ConfigError(ctx.params.where("imu_count"),
                      "node '" + ctx.id + "': imu_count " + std::to_string(wanted) + " but the dataset has " +
                          std::to_string(meta.imu_count) + " IMUs",
                      "use 0 (all IMUs of meta.yaml) or at most " + std::to_string(meta.imu_count));
  }
  if (wanted > 0) {
    meta.imu_count = wanted;
    if (!meta.imu_mounts.empty()) meta.imu_mounts.resize(wanted);
  }
  s.imu_count = meta.imu_count;
  s.imu = std::make_unique<io::ImuStreamMerger>(io::openDatasetImuStream(folder, meta));
  if (ctx.params.text("gnss_path").empty()) {
    s.gnss = openGnss(ctx, "dataset", io::datasetGnssFile(folder).string(), meta.gnss_rate_hz);
  }
  io::ValidationOptions v = io::ValidationOptions::forImu();
  if (meta.imu_rate_hz > 0) v.nominal_interval_s = 1.0 / meta.imu_rate_hz;
  auto truth = std::make_shared<io::DatasetTruthFileReader>(io::datasetTruthFile(folder), v);
  s.truth = [truth] { return truth->next(); };
}

void openImuCsv(const NodeContext& ctx, ReplayStreams& s) {
  const std::string yaml = requiredPath(ctx, "path", "for format imu_csv (the ImuCsvOptions YAML naming the data files)");
  std::vector<io::ImuCsvOptions> all = io::loadImuCsvOptions(yaml);
  std::set<int> indices;
  std::vector<std::unique_ptr<io::ImuSource>> sources;
  for (auto& o : all) {
    for (const auto& imu : o.imus) {
      if (!indices.insert(imu.imu_index).second) {
        throw ConfigError(ctx.params.where("path"), "node '" + ctx.id + "': IMU index " + std::to_string(imu.imu_index) + " appears twice in " + yaml,
                          "give every IMU its own index 0..N-1");
      }
    }
    sources.push_back(std::make_unique<io::ImuCsvReader>(std::move(o)));
  }
  s.imu_count = indices.empty() ? 0 : *indices.rbegin() + 1;
  if (indices.size() != static_cast<std::size_t>(s.imu_count) || *indices.begin() != 0) {
    throw ConfigError(ctx.params.where("path"), "node '" + ctx.id + "': the IMU indices of " + yaml + " are not 0..N-1",
                      "number the IMUs 0, 1, ... without gaps (they become channels imu[k])");
  }
  s.imu = std::make_unique<io::ImuStreamMerger>(std::move(sources));
}

void openKfGins(const NodeContext& ctx, ReplayStreams& s) {
  const std::string file = requiredPath(ctx, "path", "for format kfgins (the IMU text file)");
  io::KfGinsImuOptions o;
  o.rate_hz = ctx.params.real("kfgins_imu_rate_hz");
  o.epoch_s = ctx.params.real("epoch_s");
  std::vector<std::unique_ptr<io::ImuSource>> sources;
  sources.push_back(std::make_unique<io::KfGinsImuReader>(file, o));
  s.imu_count = 1;
  s.imu = std::make_unique<io::ImuStreamMerger>(std::move(sources));
}

}  // namespace

ReplayStreams openReplayStreams(const NodeContext& ctx) {
  ReplayStreams s;
  const std::string& format = ctx.params.text("format");
  if (format == "dataset") openDataset(ctx, s);
  else if (format == "imu_csv") openImuCsv(ctx, s);
  else if (format == "kfgins") openKfGins(ctx, s);
  else s.gnss = openGnss(ctx, "rtklib", requiredPath(ctx, "path", "for format rtklib (the .pos file)"), 0.0);
  if (!ctx.params.text("gnss_path").empty()) {
    if (format == "rtklib") {
      throw ConfigError(ctx.params.where("gnss_path"), "node '" + ctx.id + "': format rtklib reads its GNSS from path",
                        "remove gnss_path");
    }
    s.gnss = openGnss(ctx, gnssKind(ctx), ctx.resolvePath("gnss_path"), 0.0);
  }
  if (!ctx.params.text("reference_path").empty()) {
    if (format == "dataset") {
      throw ConfigError(ctx.params.where("reference_path"), "node '" + ctx.id + "': a dataset has its own truth.csv",
                        "remove reference_path, or replay the files in their own formats");
    }
    // A reference trajectory (e.g. the RTK/INS post-processed solution) on
    // the truth port, in the replay's time.
    s.truth_imu = false;
    if (ctx.params.text("reference_format") == "rtklib") {
      io::RtklibPosOptions o;
      o.valid_quality.clear();
      for (const auto q : ctx.params.integers("reference_quality")) o.valid_quality.push_back(static_cast<int>(q));
      if (ctx.params.integer("gps_week") >= 0) {
        o.epoch_gps = io::gpsTimeFromWeekSeconds(ctx.params.integer("gps_week"), fromSeconds(ctx.params.real("epoch_s")));
      }
      auto reader = std::make_shared<io::RtklibPosReader>(ctx.resolvePath("reference_path"), o);
      s.truth_attitude = false;
      s.truth_velocity = reader->hasVelocity();  // without velocity columns: position scored only
      s.truth = [reader]() -> std::optional<nav::TruthSample> {
        while (const auto fix = reader->next()) {
          if (!fix->valid) continue;  // a quality not in reference_quality
          nav::TruthSample sample;
          sample.nav.t = fix->t;
          sample.nav.llh = fix->llh;
          sample.nav.vel_enu = fix->vel_enu;
          return sample;
        }
        return std::nullopt;
      };
    } else if (ctx.params.text("reference_format") == "imanav_truth") {
      auto reader = std::make_shared<io::DatasetTruthFileReader>(ctx.resolvePath("reference_path"));
      s.truth = [reader]() { return reader->next(); };
    } else {
      io::KfGinsNavOptions o;
      o.epoch_s = ctx.params.real("epoch_s");
      o.validation = io::ValidationOptions::forGnss();
      auto reader = std::make_shared<io::KfGinsNavReader>(ctx.resolvePath("reference_path"), o);
      s.truth = [reader]() -> std::optional<nav::TruthSample> {
        const auto state = reader->next();
        if (!state) return std::nullopt;
        nav::TruthSample sample;
        sample.nav = *state;
        return sample;
      };
    }
  }
  return s;
}

}  // namespace imanav::sources

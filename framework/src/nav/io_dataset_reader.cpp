#include "imanav/nav/io/dataset_reader.hpp"

#include <memory>

#include "imanav/nav/io/dataset_gnss_file_reader.hpp"
#include "imanav/nav/io/dataset_imu_file_reader.hpp"
#include "imanav/nav/io/dataset_meta_yaml.hpp"
#include "imanav/nav/io/dataset_truth_file_reader.hpp"
#include "imanav/nav/io/read_all.hpp"

namespace imanav::nav::io {
namespace {

ValidationOptions withRate(ValidationOptions options, double rate_hz) {
  if (options.nominal_interval_s <= 0.0 && rate_hz > 0.0) options.nominal_interval_s = 1.0 / rate_hz;
  return options;
}

}  // namespace

ImuStreamMerger openDatasetImuStream(const std::filesystem::path& folder, const DatasetMeta& meta,
                                     const DatasetReadOptions& options) {
  std::vector<std::unique_ptr<ImuSource>> sources;
  for (int k = 0; k < meta.imu_count; ++k) {
    sources.push_back(std::make_unique<DatasetImuFileReader>(datasetImuFile(folder, k), k,
                                                             withRate(options.imu, meta.imu_rate_hz)));
  }
  return ImuStreamMerger(std::move(sources));
}

Dataset readDataset(const std::filesystem::path& folder, const DatasetReadOptions& options) {
  Dataset dataset;
  dataset.meta = readDatasetMeta(datasetMetaFile(folder));
  for (int k = 0; k < dataset.meta.imu_count; ++k) {
    DatasetImuFileReader reader(datasetImuFile(folder, k), k, withRate(options.imu, dataset.meta.imu_rate_hz));
    dataset.imu.push_back(readAll(reader));
  }
  DatasetGnssFileReader gnss(datasetGnssFile(folder), withRate(options.gnss, dataset.meta.gnss_rate_hz));
  dataset.gnss = readAll(gnss);
  DatasetTruthFileReader truth(datasetTruthFile(folder), withRate(options.truth, dataset.meta.imu_rate_hz));
  dataset.truth = readAll(truth);
  return dataset;
}

}  // namespace imanav::nav::io

#include "imanav/nodes/array_calibration.hpp"

#include <cmath>

#include "imanav/base/gaussian.hpp"

namespace imanav::nodes {

namespace {

struct Spread {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
};

template <class Get>
Spread spreadOf(const nav::ImuArrayCalibration& table, Get&& get, bool skip_reference) {
  std::vector<Eigen::Vector3d> values;
  for (std::size_t j = 0; j < table.imus.size(); ++j) {
    if (skip_reference && static_cast<int>(j) == table.reference_imu) continue;
    values.push_back(get(table.imus[j]));
  }
  Spread s;
  if (values.empty()) return s;
  for (const auto& v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return s;
  for (const auto& v : values) s.sigma += (v - s.mean).cwiseAbs2();
  s.sigma = (s.sigma / static_cast<double>(values.size() - 1)).cwiseSqrt();
  return s;
}

Eigen::Vector3d draw(const Spread& s, GaussianRng& rng) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = s.mean[i] + s.sigma[i] * rng();
  return v;
}

nav::SensorTriadErrors drawTriad(const nav::ImuArrayCalibration& table, bool gyro, GaussianRng& rng) {
  auto triad = [gyro](const nav::ImuDeterministicErrors& e) -> const nav::SensorTriadErrors& {
    return gyro ? e.gyro : e.accel;
  };
  nav::SensorTriadErrors t;
  t.scale = draw(spreadOf(table, [&](const auto& e) { return triad(e).scale; }, false), rng);
  t.nonorthogonality = draw(spreadOf(table, [&](const auto& e) { return triad(e).nonorthogonality; }, false), rng);
  t.misalignment = draw(spreadOf(table, [&](const auto& e) { return triad(e).misalignment; }, true), rng);
  t.bias = draw(spreadOf(table, [&](const auto& e) { return triad(e).bias; }, false), rng);
  return t;
}

}  // namespace

std::uint64_t deriveSeed(std::uint64_t base, std::uint64_t stream) {
  std::uint64_t z = base + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

nav::ImuDeterministicErrors arrayImuErrors(const nav::ImuArrayCalibration& table, int index) {
  const int m = static_cast<int>(table.imus.size());
  if (index < m) return table.imus[index];
  if (m == 1) return table.imus[0];
  GaussianRng rng(deriveSeed(kCalibrationStream, static_cast<std::uint64_t>(index)));
  nav::ImuDeterministicErrors e;
  e.accel = drawTriad(table, false, rng);
  e.gyro = drawTriad(table, true, rng);
  return e;
}

std::vector<nav::ImuDeterministicErrors> arrayErrors(const nav::ImuArrayCalibration& table, int count) {
  std::vector<nav::ImuDeterministicErrors> out;
  for (int k = 0; k < count; ++k) out.push_back(arrayImuErrors(table, k));
  return out;
}

}  // namespace imanav::nodes

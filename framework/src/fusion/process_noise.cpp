#include "imanav/fusion/process_noise.hpp"

namespace imanav::fusion {
namespace {

double triadPsd(const nav::TriadNoise& t, double window) {
  const double bias_var = t.bias_instability * t.bias_instability + t.random_walk * t.random_walk * window;
  return t.white * t.white + bias_var * window;
}

}  // namespace

ProcessNoise processNoiseFrom(const nav::ImuNoiseModel& model, double bias_window, double scale) {
  return {scale * triadPsd(model.gyro, bias_window), scale * triadPsd(model.accel, bias_window)};
}

namespace {

double markovPsd(double sigma, double tau) { return tau > 0.0 ? 2.0 * sigma * sigma / tau : 0.0; }
double rate(double tau) { return tau > 0.0 ? 1.0 / tau : 0.0; }

}  // namespace

ProcessNoise processNoiseWithSensorStates(const nav::ImuNoiseModel& m, const ScaleFactorNoise& scales,
                                          double scale) {
  const nav::TriadNoise& g = m.gyro;
  const nav::TriadNoise& a = m.accel;
  ProcessNoise q;
  q.gyro_psd = scale * g.white * g.white;
  q.accel_psd = scale * a.white * a.white;
  q.gyro_bias_psd = scale * (markovPsd(g.bias_instability, g.bias_correlation_time) + g.random_walk * g.random_walk);
  q.accel_bias_psd = scale * (markovPsd(a.bias_instability, a.bias_correlation_time) + a.random_walk * a.random_walk);
  q.gyro_scale_psd = scale * markovPsd(scales.gyro_sigma, g.bias_correlation_time);
  q.accel_scale_psd = scale * markovPsd(scales.accel_sigma, a.bias_correlation_time);
  return q;
}

nav::SensorStateModel sensorStateModel(const nav::ImuNoiseModel& m) {
  nav::SensorStateModel s;
  s.gyro_bias_rate = s.gyro_scale_rate = rate(m.gyro.bias_correlation_time);
  s.accel_bias_rate = s.accel_scale_rate = rate(m.accel.bias_correlation_time);
  return s;
}

namespace {

// The Q of discreteProcessNoise() on types of compile-time size N (fixed for
// the 9- and 6-state filters).
template <int N>
filters::StateMatrix discreteNoiseSized(const filters::StateMatrix& F_in, const filters::StateVector& qc_in,
                                        double dt) {
  constexpr int kMax = N == Eigen::Dynamic ? filters::kMaxState : N;
  const Eigen::Matrix<double, N, N, 0, kMax, kMax> F = F_in;
  const Eigen::Matrix<double, N, 1, 0, kMax, 1> qc = qc_in;
  const Eigen::Index n = qc.size();
  const double h2 = 0.5 * dt * dt, h3 = dt * dt * dt / 3.0;
  // Fq = F Qc (column k of F times qc(k)); F Qc F^T one column at a time,
  // accumulated over k in a local array the compiler vectorises.
  Eigen::Matrix<double, N, N, 0, kMax, kMax> Fq(n, n), FQF(n, n);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < n; ++i) Fq(i, k) = F(i, k) * qc(k);
  // Only the columns k with qc(k) != 0 contribute to F Qc F^T (the
  // position states have no driving noise): a zero column adds exact zeros,
  // which leave every sum as it is (finite F; a non-finite F still shows in
  // the Fq terms below, so Q is rejected as before).
  int active[kMax];
  int active_count = 0;
  for (Eigen::Index k = 0; k < n; ++k)
    if (qc(k) != 0.0) active[active_count++] = static_cast<int>(k);
  // Likewise a zero F(j, k) (F is sparse: the position rows, the sensor
  // states' blocks) adds exact zeros to column j: skipped.
  for (Eigen::Index j = 0; j < n; ++j) {
    double acc[kMax] = {};
    for (int a = 0; a < active_count; ++a) {
      const Eigen::Index k = active[a];
      const double f = F(j, k);
      if (f == 0.0) continue;
      for (Eigen::Index i = 0; i < n; ++i) acc[i] += Fq(i, k) * f;
    }
    for (Eigen::Index i = 0; i < n; ++i) FQF(i, j) = acc[i];
  }
  filters::StateMatrix Q(n, n);
  // The lower triangle, mirrored.
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i) {
      double v = (Fq(i, j) + Fq(j, i)) * h2 + FQF(i, j) * h3;
      if (i == j) v += qc(i) * dt;
      Q(i, j) = v;
      Q(j, i) = v;
    }
  }
  return Q;
}

}  // namespace

filters::StateMatrix discreteProcessNoise(const filters::StateMatrix& F, const filters::StateVector& qc, double dt) {
  switch (qc.size()) {
    case 9: return discreteNoiseSized<9>(F, qc, dt);
    case 6: return discreteNoiseSized<6>(F, qc, dt);
    case 15: return discreteNoiseSized<15>(F, qc, dt);
    case 21: return discreteNoiseSized<21>(F, qc, dt);
    default: return discreteNoiseSized<Eigen::Dynamic>(F, qc, dt);
  }
}

}  // namespace imanav::fusion

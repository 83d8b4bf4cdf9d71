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

filters::StateMatrix discreteProcessNoise(const filters::StateMatrix& F, const filters::StateVector& qc, double dt) {
  const int n = static_cast<int>(qc.size());
  filters::StateMatrix Qc = qc.asDiagonal();
  filters::StateMatrix FQ(n, n);
  FQ.noalias() = F * Qc;
  filters::StateMatrix Q = Qc * dt;
  Q += (FQ + FQ.transpose()) * (0.5 * dt * dt);
  filters::StateMatrix FQF(n, n);
  FQF.noalias() = FQ * F.transpose();
  Q += FQF * (dt * dt * dt / 3.0);
  return 0.5 * (Q + Q.transpose());
}

}  // namespace imanav::fusion

# Deterministic errors of the 5-IMU array: Table 1 of Wang et al., IEEE Access
# 2020 ("A Novel Positioning System of UAV Based on IMA-GPS Three-Layer Data
# Fusion"), in the eq. (1) model of framework/include/imanav/nav/imu_error_model.hpp.
#
#  - scale: Table 1 lists K = 1 + dK (not dK).
#  - nonorthogonality: (dA_x, dA_y, dA_z) of the paper's [dA] matrix.
#  - misalignment: mounting errors xi (zero for the reference IMU, column 1).
#  - The paper states K_G ~ K_A, dG ~ dA, xi_G ~ xi_A: the gyro entries reuse
#    the accelerometer values through YAML anchors.
#  - Gyro bias unit: Table 1 prints "rad/s"; read here as deg/s. Rationale and
#    the measured drifts for each reading: docs/imu-error-model.md.
reference_imu: 0
imus:
  - name: IMU0
    accel:
      scale: &k0 [0.997512, 0.99996, 1.005537]
      nonorthogonality: &a0 {value: [-0.00132, -0.00366, -0.00534], unit: rad}
      misalignment: &x0 {value: [0, 0, 0], unit: rad}
      bias: {value: [-0.10427, 0.325302, -0.12096], unit: m/s^2}
    gyro:
      scale: *k0
      nonorthogonality: *a0
      misalignment: *x0
      bias: {value: [-0.50962, -0.39078, 0.182876], unit: deg/s}
  - name: IMU1
    accel:
      scale: &k1 [0.996088, 0.997854, 1.01238]
      nonorthogonality: &a1 {value: [-3.09e-05, 2.23e-05, 0.00544], unit: rad}
      misalignment: &x1 {value: [0.001538, -0.00266, -0.00375], unit: rad}
      bias: {value: [-0.21078, 0.166577, 0.011041], unit: m/s^2}
    gyro:
      scale: *k1
      nonorthogonality: *a1
      misalignment: *x1
      bias: {value: [-0.19083, -0.53295, -1.12176], unit: deg/s}
  - name: IMU2
    accel:
      scale: &k2 [0.996988, 0.999626, 1.006043]
      nonorthogonality: &a2 {value: [-0.00343, -0.00118, -0.00239], unit: rad}
      misalignment: &x2 {value: [-0.00496, 0.001218, -0.00217], unit: rad}
      bias: {value: [-0.20682, 0.294312, 0.05591], unit: m/s^2}
    gyro:
      scale: *k2
      nonorthogonality: *a2
      misalignment: *x2
      bias: {value: [1.385679, -0.07615, 0.129852], unit: deg/s}
  - name: IMU3
    accel:
      scale: &k3 [0.997547, 0.999938, 1.007016]
      nonorthogonality: &a3 {value: [-0.00082, 0.00252, 0.000897], unit: rad}
      misalignment: &x3 {value: [0.000961, 0.00183, -0.00522], unit: rad}
      bias: {value: [-0.30518, 0.11771, 0.325742], unit: m/s^2}
    gyro:
      scale: *k3
      nonorthogonality: *a3
      misalignment: *x3
      bias: {value: [-0.69993, -0.4628, -0.40753], unit: deg/s}
  - name: IMU4
    accel:
      scale: &k4 [0.996405, 1.000411, 1.001638]
      nonorthogonality: &a4 {value: [-0.0034, 0.002145, 0.003183], unit: rad}
      misalignment: &x4 {value: [-0.00269, 0.002173, 0.000744], unit: rad}
      bias: {value: [-0.14069, 0.371709, 0.034028], unit: m/s^2}
    gyro:
      scale: *k4
      nonorthogonality: *a4
      misalignment: *x4
      bias: {value: [-1.31158, -0.65598, 0.840208], unit: deg/s}

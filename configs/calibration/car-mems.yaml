# The true turn-on errors of the simulated car drive's IMU (`imanav sim-drive`,
# configs/motion/car-drive.yaml): an uncalibrated industrial MEMS IMU, in the
# eq. (1) model (framework/include/imanav/nav/imu_error_model.hpp), imanav's
# RFU body axes (x right, y forward, z up). The same values as the engine
# tests' car drive (tests/fusion/car_drive.cpp).
#
# Given to single_imu_gps as `calibration:` it removes them exactly: the
# oracle run of docs/results.md ("Simulated car drive (KF-GINS formats)").
imus:
  - name: car-mems
    gyro:
      scale: [1.0015, 0.999, 1.002]                       # 1500, -1000, 2000 ppm
      bias: {value: [300, -200, 150], unit: deg/h}
    accel:
      scale: [0.999, 1.0015, 1.0008]                      # -1000, 1500, 800 ppm
      bias: {value: [5, -8, 10], unit: mg}

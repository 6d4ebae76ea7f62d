# Sensor models and the navigation filter: microseconds per simulated second at the MPU-6000's
# 1 kHz (compare with bench_missions, the whole closed loop).
arclmi_add_benchmark(bench_estimation SOURCES bench_estimation.cpp
  LIBS arclmi_estimation arclmi_sensors)

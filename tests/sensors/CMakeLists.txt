# Tests of the sensor models: statistics against the declared densities (Allan deviation for the
# IMU), quantisation, ranges, rates, latency, the accelerometer against the plant's forces.
arclmi_add_test(sensors_test SOURCES sensor_models_test.cpp LIBS arclmi_sensors arclmi_vehicle)

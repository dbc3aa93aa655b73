# sensor/sensor_settings.hpp is the plain data a scenario reads (sensor).
add_library(tss_sensor_settings INTERFACE)
tss_target_headers(tss_sensor_settings sensor_settings.hpp)

add_library(tss_sensor position_sensor.cpp)
tss_target_headers(tss_sensor)
target_link_libraries(tss_sensor PUBLIC tss_sensor_settings Eigen3::Eigen)

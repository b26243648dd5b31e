# Sensing: plant truth -> what a flight computer sees (SensorData), and the commanded vs
# measured pairs the detectors watch (SignalFrame).
#   vtol_sensing        DDS-free core (sensor models, pairing)
#   vtol_sensing_node   the core bound to topics; vtol-sensing its tiny main

# Plant truth types (header only). Here rather than in sim/ because sim/ is optional
# (VTOL_BUILD_SIM) and sensing consumes them; the plant produces them.
add_library(vtol_plant_truth INTERFACE)
target_include_directories(vtol_plant_truth INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vtol_plant_truth INTERFACE vtol_common_types Eigen3::Eigen)

vtol_library(vtol_sensing
  SOURCES
    src/airspeed_filter.cpp
    src/sensor_config.cpp
    src/sensor_model.cpp
    src/signal_pairing.cpp
  DEPS vtol_plant_truth vtol_vehicle vtol_common_config Eigen3::Eigen)

add_subdirectory(node)

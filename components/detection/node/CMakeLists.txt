# The detector's DDS shell: the node on the component host and the main.
add_library(vtol_detection_node STATIC detector_node.cpp)
target_include_directories(vtol_detection_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_detection_node PUBLIC vtol_detection vtol_common_dds)
vtol_warnings(vtol_detection_node)
vtol_executable(vtol-detector SOURCES main.cpp DEPS vtol_detection_node vtol_detection_config)

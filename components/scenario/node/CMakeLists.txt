# The scenario process (DDS node around the judge and the fault schedule).
add_library(vtol_scenario_node STATIC scenario_node.cpp)
target_include_directories(vtol_scenario_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_scenario_node PUBLIC vtol_scenario vtol_plant_truth_messages vtol_common_dds)
vtol_warnings(vtol_scenario_node)
vtol_executable(vtol-scenario SOURCES main.cpp DEPS vtol_scenario_node vtol_common_util)

# The plant's DDS shell: truth and command edges, the lockstep clock, the main.
add_library(vtol_sim_node STATIC plant_messages.cpp plant_node.cpp)
target_include_directories(vtol_sim_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_sim_node PUBLIC vtol_sim vtol_plant_truth_messages vtol_common_dds)
vtol_warnings(vtol_sim_node)

vtol_executable(vtol-plant SOURCES main.cpp DEPS vtol_sim_node)

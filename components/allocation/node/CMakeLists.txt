# The allocator's DDS node and process.
# The edge conversions alone (no DDS entities): the node, its tests and the fuzz targets.
add_library(vtol_allocation_messages STATIC allocator_messages.cpp)
target_include_directories(vtol_allocation_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_allocation_messages PUBLIC vtol_allocation vtol_idl)
vtol_warnings(vtol_allocation_messages)

add_library(vtol_allocation_node STATIC allocator_node.cpp)
target_include_directories(vtol_allocation_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_allocation_node PUBLIC vtol_allocation_messages vtol_sensing_messages vtol_common_dds)
vtol_warnings(vtol_allocation_node)
vtol_executable(vtol-allocator SOURCES main.cpp DEPS vtol_allocation_node vtol_common_util vtol_fast_malloc)
